using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.9 Quadrilaterals and Polygons, one primitive type per scene, filled on the left and outlined on
/// the right so the edges show. Quads: two quads of four vertices each, ordered bottom-left,
/// bottom-right, top-right, top-left (counter-clockwise). Quad strip: vertices in left/right pairs going
/// up; after the first four, each pair adds a quad. Polygon: one convex hexagon, closed automatically.
/// </summary>
public sealed class QuadsAndPolygons(PrimitiveType type) : Game
{
    public override void Render()
    {
        Draw(-0.5f);
        GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Line);
        Draw(0.5f);
        GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Fill);
    }

    void Draw(float cx)
    {
        GL.Begin(type);
        switch (type)
        {
            case PrimitiveType.Quads:
                for (int q = 0; q < 2; ++q)
                {
                    float y0 = -0.7f + q * 0.8f, y1 = y0 + 0.6f;
                    GL.Vertex3(cx - 0.3f, y0, 0.0f);
                    GL.Vertex3(cx + 0.3f, y0, 0.0f);
                    GL.Vertex3(cx + 0.3f, y1, 0.0f);
                    GL.Vertex3(cx - 0.3f, y1, 0.0f);
                }
                break;
            case PrimitiveType.QuadStrip:
                for (int pair = 0; pair < 4; ++pair)
                {
                    float y = -0.7f + pair * 0.45f;
                    float lean = pair % 2 == 0 ? 0.0f : 0.08f; // uneven quads, so each one shows
                    GL.Vertex3(cx - 0.3f + lean, y, 0.0f);
                    GL.Vertex3(cx + 0.3f + lean, y, 0.0f);
                }
                break;
            case PrimitiveType.Polygon:
                for (int i = 0; i < 6; ++i)
                {
                    double angle = i * Math.PI / 3.0;
                    GL.Vertex3(cx + 0.35f * (float)Math.Cos(angle), 0.5f * (float)Math.Sin(angle), 0.0f);
                }
                break;
            default:
                throw new InvalidOperationException($"{type}: this scene draws Quads, QuadStrip or Polygon");
        }
        GL.End();
    }
}
