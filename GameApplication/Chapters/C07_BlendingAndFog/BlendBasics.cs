using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C07_BlendingAndFog;

/// <summary>
/// 1.7.1 Blending, in normalised device coordinates (no matrices). Left: the book's worked example, an
/// opaque red square (the destination) with a 50% blue square (the source) over it: with
/// SrcAlpha, OneMinusSrcAlpha the overlap is 0.5·blue + 0.5·red = (0.5, 0, 0.5). Right: blue squares of
/// alpha 0, 0.25, 0.5, 0.75 and 1 across a red bar: the further from 0 the alpha, the more the blue
/// replaces what is behind it, over the bar and over the background alike.
/// </summary>
public sealed class BlendBasics : Game
{
    public static readonly float[] Alphas = [0f, 0.25f, 0.5f, 0.75f, 1f];

    public override void Initialize()
    {
        GL.Enable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
    }

    public override void Render()
    {
        // The destination is drawn first: blending combines each new fragment with what is already there.
        GL.Color4(1f, 0f, 0f, 1f);
        Rect(-0.9f, -0.2f, -0.2f, 0.6f);
        GL.Color4(0f, 0f, 1f, 0.5f);
        Rect(-0.55f, -0.55f, 0.15f, 0.25f);

        GL.Color4(1f, 0f, 0f, 1f);
        Rect(0.25f, -0.12f, 0.95f, 0.12f);
        for (int i = 0; i < Alphas.Length; i++)
        {
            float left = 0.25f + i * 0.14f;
            GL.Color4(0f, 0f, 1f, Alphas[i]);
            Rect(left + 0.02f, -0.4f, left + 0.12f, 0.4f);
        }
    }

    /// <summary>A counter-clockwise quad from (left, bottom) to (right, top).</summary>
    public static void Rect(float left, float bottom, float right, float top)
    {
        GL.Begin(PrimitiveType.Quads);
        GL.Vertex2(left, bottom);
        GL.Vertex2(right, bottom);
        GL.Vertex2(right, top);
        GL.Vertex2(left, top);
        GL.End();
    }
}
