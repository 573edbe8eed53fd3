using GameFramework;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.7 Polygons, face culling "Try it!": a counter-clockwise triangle with back faces culled is
/// visible, because GL treats CCW as front-facing by default. Space switches to
/// <c>GL.FrontFace(FrontFaceDirection.Cw)</c>: the same triangle now counts as a back face and disappears.
/// The book's winding example uses three collinear vertices, which draw nothing; this one is a real
/// triangle, A(0.5,0.5) then C(-0.5,-0.5) then B(0.5,-0.5) (A, B, C would be clockwise).
/// </summary>
public sealed class Culling : Game
{
    bool frontIsClockwise;

    public override void Initialize()
    {
        GL.Enable(EnableCap.CullFace);
        GL.CullFace(CullFaceMode.Back);
    }

    public override void Update(float dTime)
    {
        if (Input.KeyPressed(Key.Space)) frontIsClockwise = !frontIsClockwise;
    }

    public override void Render()
    {
        GL.FrontFace(frontIsClockwise ? FrontFaceDirection.Cw : FrontFaceDirection.Ccw);
        GL.Begin(PrimitiveType.Triangles);
        GL.Vertex3(0.5f, 0.5f, 0.0f);
        GL.Vertex3(-0.5f, -0.5f, 0.0f);
        GL.Vertex3(0.5f, -0.5f, 0.0f);
        GL.End();
    }
}
