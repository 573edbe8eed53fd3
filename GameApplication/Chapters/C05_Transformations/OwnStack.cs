using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.10.2 Make your own stack, the book's usage example written with GL's own stack, as the twin of
/// <see cref="OwnStackCustom"/>: camera at (-5, 5, -2); cube 1 (red) at (-2, 1, 3), 45° about X, half
/// size; cube 2 (green) the same but at (2, 1, -3) and, pushed inside it, a sub-cube (blue) with cube 1's
/// transform again, relative to cube 2: a quarter size, beside it. The book draws no grid and no colours
/// here; both twins add them so the cubes can be told apart. In the book cube 2 has cube 1's transform, so
/// the two coincide (only one can pass the depth test) and the sub-cube lands off the right edge; cube 2 is
/// moved so every cube the example is about shows (see errata).
/// </summary>
public sealed class OwnStack : MatrixScene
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
        Perspective(60.0f, (float)Width / (float)Height, 0.01f, 1000.0f);

        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        LookAt(-5.0f, 5.0f, -2.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();

        GL.PushMatrix(); // cube 1
        GL.Color3(1.0f, 0.0f, 0.0f);
        CubeTransform();
        DrawCube();
        GL.PopMatrix();

        GL.PushMatrix(); // cube 2
        GL.Color3(0.0f, 1.0f, 0.0f);
        GL.Translate(2.0f, 1.0f, -3.0f);
        GL.Rotate(45.0f, 1.0f, 0.0f, 0.0f);
        GL.Scale(0.5f, 0.5f, 0.5f);
        DrawCube();
        {
            GL.PushMatrix(); // sub-cube, relative to cube 2
            GL.Color3(0.0f, 0.0f, 1.0f);
            CubeTransform();
            DrawCube();
            GL.PopMatrix();
        }
        GL.PopMatrix();
    }

    static void CubeTransform()
    {
        GL.Translate(-2.0f, 1.0f, 3.0f);
        GL.Rotate(45.0f, 1.0f, 0.0f, 0.0f);
        GL.Scale(0.5f, 0.5f, 0.5f);
    }
}
