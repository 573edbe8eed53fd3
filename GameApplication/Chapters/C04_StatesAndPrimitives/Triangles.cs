using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.8 Triangles: "Draw a full screen triangle", bottom-left, bottom-right, top-centre (counter-clockwise,
/// so front-facing). With <c>degenerate: true</c> it is the book's (1,0,0), (1,0,0), (0,1,0) instead: zero
/// area, which "WILL NOT RENDER as a line", so nothing shows.
/// </summary>
public sealed class Triangles(bool degenerate = false) : Game
{
    public override void Render()
    {
        GL.Begin(PrimitiveType.Triangles);
        if (degenerate)
        {
            GL.Vertex3(1.0f, 0.0f, 0.0f);
            GL.Vertex3(1.0f, 0.0f, 0.0f);
            GL.Vertex3(0.0f, 1.0f, 0.0f);
        }
        else
        {
            GL.Vertex3(-1.0f, -1.0f, 0.0f);
            GL.Vertex3(1.0f, -1.0f, 0.0f);
            GL.Vertex3(0.0f, 1.0f, 0.0f);
        }
        GL.End();
    }
}
