using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.8 Triangles, strips and fans, drawn in line mode so every triangle's edges show, with the
/// vertices as points. Left: a triangle strip of 6 vertices in zig-zag order (top, bottom, top, ...)
/// making 4 triangles, as in the book's strip figure: each vertex after the first two forms a triangle
/// with the previous two. Right: a fan of a centre and 9 rim vertices, the last equal to the first rim
/// vertex to close it, making 8 triangles: each rim vertex forms a triangle with the centre and the
/// previous rim vertex.
/// </summary>
public sealed class StripsAndFans : Game
{
    public override void Render()
    {
        GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Line);
        GL.Begin(PrimitiveType.TriangleStrip);
        EmitStrip();
        GL.End();
        GL.Begin(PrimitiveType.TriangleFan);
        EmitFan();
        GL.End();
        GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Fill);

        GL.PointSize(6.0f);
        GL.Begin(PrimitiveType.Points);
        EmitStrip();
        EmitFan();
        GL.End();
        GL.PointSize(1.0f);
    }

    static void EmitStrip()
    {
        for (int i = 0; i < 6; ++i)
        {
            float x = -0.9f + (i / 2) * 0.3f + (i % 2) * 0.15f;
            GL.Vertex3(x, i % 2 == 0 ? 0.3f : -0.3f, 0.0f);
        }
    }

    static void EmitFan()
    {
        const float cx = 0.45f, cy = 0.0f;
        GL.Vertex3(cx, cy, 0.0f);
        for (int i = 0; i < 9; ++i)
        {
            double angle = (i % 8) * Math.PI / 4.0; // the 9th rim vertex repeats the first
            GL.Vertex3(cx + 0.35f * (float)Math.Cos(angle), cy + 0.45f * (float)Math.Sin(angle), 0.0f);
        }
    }
}
