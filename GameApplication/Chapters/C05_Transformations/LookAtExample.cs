using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.4.4 View: the camera at (0.5, 0.5, 0.5) looking at the origin. The view matrix moves the world
/// around the camera; there is still no projection, so the grid is an orthographic diamond lattice,
/// cut off where it leaves the -1..1 depth range. X goes right-down, Z left-down, Y up.
/// </summary>
public sealed class LookAtExample : MatrixScene
{
    Grid grid = null!;

    public override void Initialize() => grid = new Grid();

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        LookAt(0.5f, 0.5f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();
    }
}
