using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.5 Points, two points efficiently: one Begin/End block (one draw call) with both vertices instead
/// of a block each. The second point, at y = 1, lies on the top edge of the screen and may not show.
/// </summary>
public sealed class TwoPoints : Game
{
    public override void Render()
    {
        GL.Begin(PrimitiveType.Points);
        GL.Vertex3(0.0f, 0.0f, 0.0f);
        GL.Vertex3(0.0f, 1.0f, 0.0f);
        GL.End();
    }
}
