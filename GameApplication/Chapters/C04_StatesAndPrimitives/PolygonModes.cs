using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.7 Polygons, "On your own": five squares, each a <c>PrimitiveType.Polygon</c> of four vertices,
/// each drawn after a different <c>GL.PolygonMode</c> call. Front and back modes are separate states and
/// each call changes only the faces it names, so the modes accumulate from square to square.
/// With <c>clockwise: false</c> the squares are counter-clockwise (front-facing): outline, outline (the
/// front is still Line), filled, filled (Back Line leaves the front at Fill), outline. With
/// <c>clockwise: true</c> the same squares face away: filled (back is still Fill), four corner points (6 px, PointSize),
/// filled, outline, outline. The modes are reset to Fill at the start and end of each frame.
/// </summary>
public sealed class PolygonModes(bool clockwise = false) : Game
{
    static readonly (MaterialFace Face, PolygonMode Mode)[] Modes =
    [
        (MaterialFace.Front, PolygonMode.Line),
        (MaterialFace.Back, PolygonMode.Point),
        (MaterialFace.FrontAndBack, PolygonMode.Fill),
        (MaterialFace.Back, PolygonMode.Line),
        (MaterialFace.FrontAndBack, PolygonMode.Line),
    ];

    public override void Render()
    {
        GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Fill);
        GL.PointSize(6.0f); // Point mode draws each vertex as a point: at 1 px the four corners are hard to see
        const float half = 0.15f;
        for (int i = 0; i < Modes.Length; ++i)
        {
            float x = -0.8f + 0.4f * i;
            GL.PolygonMode(Modes[i].Face, Modes[i].Mode);
            GL.Begin(PrimitiveType.Polygon);
            if (clockwise)
            {
                GL.Vertex3(x - half, -half, 0.0f);
                GL.Vertex3(x - half, half, 0.0f);
                GL.Vertex3(x + half, half, 0.0f);
                GL.Vertex3(x + half, -half, 0.0f);
            }
            else
            {
                GL.Vertex3(x - half, -half, 0.0f);
                GL.Vertex3(x + half, -half, 0.0f);
                GL.Vertex3(x + half, half, 0.0f);
                GL.Vertex3(x - half, half, 0.0f);
            }
            GL.End();
        }
        GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Fill);
        GL.PointSize(1.0f);
    }
}
