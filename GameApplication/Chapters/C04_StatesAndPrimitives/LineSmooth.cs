using GameFramework;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.5 and 1.4.6, anti-aliasing points and lines: the left half draws slanted lines and big points
/// with smoothing off (square points, stair-stepped lines), the right half the same with
/// <c>EnableCap.LineSmooth</c> and <c>EnableCap.PointSmooth</c> on (round points, soft edges). Smoothing
/// writes each edge pixel's coverage into alpha; only blending (taught in 1.7) turns that into a soft edge,
/// so the right half blends with SrcAlpha, OneMinusSrcAlpha. S turns the right half's smoothing off and on,
/// to compare.
/// </summary>
public sealed class LineSmooth : Game
{
    bool smooth = true;

    public override void Update(float dTime)
    {
        if (Input.KeyPressed(Key.S)) smooth = !smooth;
    }

    public override void Render()
    {
        DrawSet(-0.5f);

        if (smooth)
        {
            if (!GL.IsEnabled(EnableCap.LineSmooth)) GL.Enable(EnableCap.LineSmooth);
            if (!GL.IsEnabled(EnableCap.PointSmooth)) GL.Enable(EnableCap.PointSmooth);
            // The coverage is in alpha: without blending the edges would stay hard.
            GL.Enable(EnableCap.Blend);
            GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
        }
        DrawSet(0.5f);
        GL.Disable(EnableCap.LineSmooth);
        GL.Disable(EnableCap.PointSmooth);
        GL.Disable(EnableCap.Blend);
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
