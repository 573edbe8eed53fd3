using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.4.2 Rotation, "On your own": rotate 90° about X, then 180° about Z (degrees, counter-clockwise about
/// the axis). Together they map (x, y, z) to (-x, -z, -y): the grid faces the viewer as a lattice, the red
/// X axis points left and the blue Z axis down.
/// </summary>
public sealed class RotateSample : MatrixScene
{
    Grid grid = null!;

    public override void Initialize() => grid = new Grid();

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        GL.Rotate(90.0f, 1.0f, 0.0f, 0.0f);
        GL.Rotate(180.0f, 0.0f, 0.0f, 1.0f);
        grid.Render();
    }
}
