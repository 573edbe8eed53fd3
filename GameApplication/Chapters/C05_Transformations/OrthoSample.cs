using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.7 Projections, orthographic: the box demo with <c>GL.Ortho(-5, 5, -5, 5, -5, 5)</c> on the
/// projection stack. The default projection is Ortho(-1, 1, -1, 1, -1, 1), so this box five times as big
/// shrinks everything to a fifth about the centre and lets more of the grid through the depth range.
/// Parallel lines stay parallel: no foreshortening.
/// </summary>
public sealed class OrthoSample : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        GL.Ortho(-5, 5, -5, 5, -5, 5);

        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        LookAt(0.5f, 0.5f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();

        GL.Translate(0.20f, 0.0f, -0.25f);
        GL.Rotate(45.0f, 1.0f, 0.0f, 0.0f);
        GL.Rotate(73.0f, 0.0f, 1.0f, 0.0f);
        GL.Scale(0.05f, 0.05f, 0.05f);
        GL.Color3(1.0f, 0.0f, 0.0f);
        DrawCube();
    }
}
