using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.3 OpenGL and Matrices: the grid with identity matrices. The X-Z plane is seen edge-on, so "we
/// will only see two lines": the grid as one grey line across the middle (red over its right half, the
/// X axis) and the green Y axis going up from the centre; the blue Z axis points at the viewer.
/// </summary>
public sealed class GridBaseline : MatrixScene
{
    Grid grid = null!;

    public override void Initialize() => grid = new Grid();

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        grid.Render();
    }
}
