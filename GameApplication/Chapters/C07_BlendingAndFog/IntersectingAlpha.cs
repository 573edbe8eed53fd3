using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using Grid = GameApplication.Chapters.C05_Transformations.Grid;

namespace GameApplication.Chapters.C07_BlendingAndFog;

/// <summary>
/// 1.7.1.3 Issues, "intersecting alpha": a blue and a green translucent plane cross each other. Whichever is
/// drawn first writes depth over its whole area, so the half of the second plane that lies behind it is
/// rejected, and no drawing order of the two whole planes is right ("don't ever have two transparent objects
/// cross each other"; the real fixes are splitting the planes or depth peeling).
/// </summary>
public sealed class IntersectingAlpha : Game
{
    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        Matrix4 perspective = Matrix4.Perspective(60.0f, width / (float)height, 0.01f, 1000.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Render()
    {
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(4f, 3f, -5f), new Vector3(0f, 0.8f, 0f), new Vector3(0f, 1f, 0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);
        GL.Disable(EnableCap.DepthTest);
        new Grid(true).Render();
        GL.Enable(EnableCap.DepthTest);

        // Blue in the plane z = 0, green in the plane x = 0: they cross along the Y axis.
        GL.Color4(0f, 0f, 1f, 0.5f);
        GL.Begin(PrimitiveType.Quads);
        GL.Vertex3(-1.5f, 0f, 0f); GL.Vertex3(1.5f, 0f, 0f); GL.Vertex3(1.5f, 2f, 0f); GL.Vertex3(-1.5f, 2f, 0f);
        GL.End();
        GL.Color4(0f, 1f, 0f, 0.5f);
        GL.Begin(PrimitiveType.Quads);
        GL.Vertex3(0f, 0f, -1.5f); GL.Vertex3(0f, 0f, 1.5f); GL.Vertex3(0f, 2f, 1.5f); GL.Vertex3(0f, 2f, -1.5f);
        GL.End();
    }
}
