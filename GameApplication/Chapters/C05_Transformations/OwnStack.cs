using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.10.2 Make your own stack, the book's usage example written with GL's own stack, as the twin of
/// <see cref="OwnStackCustom"/>: camera at (-5, 5, -2); cube 1 (red) at (-2, 1, 3), 45° about X, half
/// size; cube 2 (green) with the same transform and, pushed inside it, a sub-cube (blue) with that
/// transform again, relative to cube 2: a quarter size, further out. The book draws no grid and no
/// colours here; both twins add them so the cubes can be told apart. Cubes 1 and 2 coincide, as in the
/// book; red shows, because the default depth test (Less) rejects green's equal depths.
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
        CubeTransform();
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
