using GameFramework;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.7 Polygons, anti-aliasing "On Your Own": disable polygon smoothing and draw a triangle on the
/// left, enable it and draw the same triangle on the right. Smoothing only works in Fill mode and writes
/// each edge pixel's coverage into alpha: only blending (taught in 1.7) makes the softened edges show, so the
/// right triangle blends with SrcAlpha, OneMinusSrcAlpha. Both interiors are plain white. S turns the right
/// triangle's smoothing off and on, to compare.
/// </summary>
public sealed class PolygonSmooth : Game
{
    bool smooth = true;

    public override void Update(float dTime)
    {
        if (Input.KeyPressed(Key.S)) smooth = !smooth;
    }

    public override void Render()
    {
        GL.Disable(EnableCap.PolygonSmooth);
        DrawTriangle(-0.5f);

        if (smooth)
        {
            if (!GL.IsEnabled(EnableCap.PolygonSmooth)) GL.Enable(EnableCap.PolygonSmooth);
            // The coverage is in alpha: without blending the edges would stay hard.
            GL.Enable(EnableCap.Blend);
            GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
        }
        DrawTriangle(0.5f);
        GL.Disable(EnableCap.PolygonSmooth);
        GL.Disable(EnableCap.Blend);
    }

    /// <summary>The exercise's triangle around x = <paramref name="centreX"/> (polygon-smooth-accum draws it too).</summary>
    internal static void DrawTriangle(float centreX)
    {
        GL.Begin(PrimitiveType.Triangles);
        GL.Vertex3(centreX - 0.4f, -0.5f, 0.0f);
        GL.Vertex3(centreX + 0.35f, -0.3f, 0.0f);
        GL.Vertex3(centreX - 0.1f, 0.6f, 0.0f);
        GL.End();
    }
}
