using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.5 Function Order, the box demo and its solution (1.5.5.1): the grid under the view only, then a red
/// cube scaled to 0.05, rotated 73° about Y and 45° about X, and moved by (0.20, 0, -0.25). The model
/// matrix is T·Rx·Ry·S and GL multiplies each call on the right, so the calls come in the reverse of
/// the order they act: translate first, scale last.
/// </summary>
public sealed class BoxDemo : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        // No depth test, as in the book until Mr.Roboto (1.5.9): with no projection, NDC z is eye z unflipped,
        // so under GL_LESS the farther surface would win. Later drawing simply covers earlier drawing.
    }

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        LookAt(0.5f, 0.5f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();

        GL.Translate(0.20f, 0.0f, -0.25f); // translate last (called first)
        GL.Rotate(45.0f, 1.0f, 0.0f, 0.0f);
        GL.Rotate(73.0f, 0.0f, 1.0f, 0.0f); // rotate second
        GL.Scale(0.05f, 0.05f, 0.05f);      // scale first (called last)
        GL.Color3(1.0f, 0.0f, 0.0f);
        DrawCube();
    }
}
