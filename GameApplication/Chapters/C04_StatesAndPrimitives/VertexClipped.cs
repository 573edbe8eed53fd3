using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.4 Vertex: the book's example line from (2,1,3) to (6,-1,8). Every point of it has x &gt; 1, outside
/// the -1..1 box of normalised device coordinates, so it is clipped away and the frame stays empty.
/// </summary>
public sealed class VertexClipped : Game
{
    public override void Render()
    {
        GL.Begin(PrimitiveType.Lines);
        GL.Vertex3(2.0f, 1.0f, 3.0f);
        GL.Vertex3(6.0f, -1.0f, 8.0f);
        GL.End();
    }
}
