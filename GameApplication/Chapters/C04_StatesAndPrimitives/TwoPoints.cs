using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.5 Points, two points efficiently: one Begin/End block (one draw call) with both vertices instead
/// of a block each. The book's second point is at (0, 1, 0), exactly on the top edge, where it falls outside
/// the last pixel row and does not show; here it is at (0, 0.5, 0), a quarter of the screen above the first
/// (see errata).
/// </summary>
public sealed class TwoPoints : Game
{
    public override void Render()
    {
        GL.Begin(PrimitiveType.Points);
        GL.Vertex3(0.0f, 0.0f, 0.0f);
        GL.Vertex3(0.0f, 0.5f, 0.0f);
        GL.End();
    }
}
