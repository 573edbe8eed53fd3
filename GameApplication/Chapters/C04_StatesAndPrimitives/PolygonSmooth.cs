using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.7 Polygons, anti-aliasing "On Your Own": disable polygon smoothing and draw a triangle on the
/// left, enable it and draw the same triangle on the right. Smoothing only works in Fill mode and needs
/// blending (chapter 1.7) before the softened edges show; both interiors are plain white.
/// </summary>
public sealed class PolygonSmooth : Game
{
    public override void Render()
    {
        GL.Disable(EnableCap.PolygonSmooth);
        DrawTriangle(-0.5f);

        if (!GL.IsEnabled(EnableCap.PolygonSmooth)) GL.Enable(EnableCap.PolygonSmooth);
        DrawTriangle(0.5f);
        GL.Disable(EnableCap.PolygonSmooth);
    }

    static void DrawTriangle(float centreX)
    {
        GL.Begin(PrimitiveType.Triangles);
        GL.Vertex3(centreX - 0.4f, -0.5f, 0.0f);
        GL.Vertex3(centreX + 0.35f, -0.3f, 0.0f);
        GL.Vertex3(centreX - 0.1f, 0.6f, 0.0f);
        GL.End();
    }
}
