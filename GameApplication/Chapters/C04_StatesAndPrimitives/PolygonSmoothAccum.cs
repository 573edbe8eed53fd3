using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.7 Polygons, anti-aliasing the way that works on every implementation (the Red Book's, chapter 10): GL may
/// ignore <c>PolygonSmooth</c> (Mesa's software renderer does, so <see cref="PolygonSmooth"/> shows two hard
/// triangles), but the accumulation buffer (1.11.14) can average the same triangle drawn eight times, each time
/// shifted by less than a pixel. An edge pixel is covered in some of the eight pictures and not in others, so it
/// ends up between the triangle's white and the background: a soft edge. The shift goes into the projection
/// matrix as a translation of a fraction of a pixel in normalised device coordinates (2/width per pixel).
/// Left: the triangle drawn once, hard-edged. Right: the same triangle averaged over eight jittered pictures.
/// </summary>
public sealed class PolygonSmoothAccum : Game
{
    /// <summary>The Red Book's eight sub-pixel offsets (its j8 table), centred on the pixel.</summary>
    public static readonly (float X, float Y)[] Jitter =
    [
        (0.0625f, -0.0625f), (-0.4375f, 0.4375f), (-0.1875f, 0.1875f), (0.1875f, 0.3125f),
        (0.3125f, -0.3125f), (0.4375f, 0.0625f), (-0.0625f, -0.4375f), (-0.3125f, -0.1875f),
    ];

    public override void Render()
    {
        for (int i = 0; i < Jitter.Length; i++)
        {
            GL.Clear(ClearBufferMask.ColorBufferBit);
            GL.MatrixMode(MatrixMode.Projection);
            GL.LoadIdentity();
            PolygonSmooth.DrawTriangle(-0.5f); // not shifted: every picture the same, so its average keeps the hard edge
            GL.Translate(Jitter[i].X * 2.0f / Width, Jitter[i].Y * 2.0f / Height, 0.0f);
            PolygonSmooth.DrawTriangle(0.5f);
            // The first picture replaces what the buffer held, the others are added, each weighted 1/8.
            GL.Accum(i == 0 ? AccumOp.Load : AccumOp.Accum, 1.0f / Jitter.Length);
        }
        GL.Accum(AccumOp.Return, 1.0f);
        GL.LoadIdentity();
        GL.MatrixMode(MatrixMode.Modelview);
    }
}
