using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.6 Matrix Stacks, "On your own": three cubes, red, blue and green, each at its own place. Each
/// model transform sits between PushMatrix and PopMatrix, so the next cube starts again from the view
/// matrix instead of from the previous cube (no "undo" sequence needed). Still no projection, so
/// everything is small and within 0.5 of the origin to fit in NDC space.
/// </summary>
public sealed class MatrixStacks : MatrixScene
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
        GL.LoadIdentity();                 // stack height: 1
        LookAt(0.5f, 0.5f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();

        GL.PushMatrix();                   // stack height: 2
        GL.Translate(0.20f, 0.0f, -0.25f);
        GL.Rotate(45.0f, 1.0f, 0.0f, 0.0f);
        GL.Rotate(73.0f, 0.0f, 1.0f, 0.0f);
        GL.Scale(0.05f, 0.05f, 0.05f);
        GL.Color3(1.0f, 0.0f, 0.0f);
        DrawCube();
        GL.PopMatrix();                    // stack height: 1, back to the view

        GL.PushMatrix();
        GL.Translate(-0.25f, 0.1f, 0.2f);
        GL.Rotate(30.0f, 0.0f, 1.0f, 0.0f);
        GL.Scale(0.05f, 0.05f, 0.05f);
        GL.Color3(0.0f, 0.0f, 1.0f);
        DrawCube();
        GL.PopMatrix();

        GL.PushMatrix();
        GL.Translate(0.0f, 0.3f, 0.0f);
        GL.Rotate(33.0f, 0.0f, 0.0f, 1.0f);
        GL.Rotate(97.0f, 0.0f, 1.0f, 0.0f);
        GL.Scale(0.04f, 0.04f, 0.04f);
        GL.Color3(0.0f, 1.0f, 0.0f);
        DrawCube();
        GL.PopMatrix();
    }
}
