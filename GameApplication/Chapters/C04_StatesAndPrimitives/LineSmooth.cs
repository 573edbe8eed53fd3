using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.5 and 1.4.6, anti-aliasing points and lines: the left half draws slanted lines and big points
/// with smoothing off (square points, stair-stepped lines), the right half the same with
/// <c>EnableCap.LineSmooth</c> and <c>EnableCap.PointSmooth</c> on (round points). Smoothing writes the
/// pixel coverage into alpha; without blending (chapter 1.7) the edges stay hard, so how much shows is up
/// to the implementation.
/// </summary>
public sealed class LineSmooth : Game
{
    public override void Render()
    {
        DrawSet(-0.5f);

        if (!GL.IsEnabled(EnableCap.LineSmooth)) GL.Enable(EnableCap.LineSmooth);
        if (!GL.IsEnabled(EnableCap.PointSmooth)) GL.Enable(EnableCap.PointSmooth);
        DrawSet(0.5f);
        GL.Disable(EnableCap.LineSmooth);
        GL.Disable(EnableCap.PointSmooth);
    }

    static void DrawSet(float centreX)
    {
        GL.LineWidth(3.0f);
        GL.Begin(PrimitiveType.Lines);
        for (int i = 0; i < 4; ++i)
        {
            float y = 0.8f - i * 0.2f;
            GL.Vertex3(centreX - 0.4f, y - 0.1f, 0.0f);
            GL.Vertex3(centreX + 0.4f, y + 0.05f * i, 0.0f);
        }
        GL.End();
        GL.LineWidth(1.0f);

        GL.PointSize(12.0f);
        GL.Begin(PrimitiveType.Points);
        for (int i = 0; i < 3; ++i) GL.Vertex3(centreX - 0.25f + 0.25f * i, -0.4f, 0.0f);
        GL.End();
        GL.PointSize(1.0f);
    }
}
