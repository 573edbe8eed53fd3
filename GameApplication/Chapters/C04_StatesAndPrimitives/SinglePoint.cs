using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>1.4.5 Points: "a tiny white pixel in the middle of your screen".</summary>
public sealed class SinglePoint : Game
{
    public override void Render()
    {
        GL.Begin(PrimitiveType.Points);
        GL.Vertex3(0.0f, 0.0f, 0.0f);
        GL.End();
    }
}
