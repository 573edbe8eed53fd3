using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>1.4.6 Lines: one line from (-2,-1) to (2,1), clipped where it leaves the screen.</summary>
public sealed class SingleLine : Game
{
    public override void Render()
    {
        GL.Begin(PrimitiveType.Lines);
        GL.Vertex3(-2.0f, -1.0f, 0.0f);
        GL.Vertex3(2.0f, 1.0f, 0.0f);
        GL.End();
    }
}
