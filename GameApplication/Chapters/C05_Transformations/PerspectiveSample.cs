using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.7 Projections, perspective (and 1.5.8, where the viewport is set first): 60° vertical field of view,
/// the window's aspect ratio, near 0.1, far 100; the camera at (10, 10, 10). The grid is a diamond whose
/// far lines are closer together than its near ones, with the box demo's tiny red cube near the origin.
/// </summary>
public sealed class PerspectiveSample : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Render()
    {
        GL.Viewport(0, 0, Width, Height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        float aspect = (float)Width / (float)Height;
        Perspective(60.0f, aspect, 0.1f, 100.0f);

        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        LookAt(10.0f, 10.0f, 10.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();

        GL.Translate(0.20f, 0.0f, -0.25f);
        GL.Rotate(45.0f, 1.0f, 0.0f, 0.0f);
        GL.Rotate(73.0f, 0.0f, 1.0f, 0.0f);
        GL.Scale(0.05f, 0.05f, 0.05f);
        GL.Color3(1.0f, 0.0f, 0.0f);
        DrawCube();
    }
}
