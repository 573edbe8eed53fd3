using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.4.1 Translation: the grid moved by (0.5, 0.5, 0.5). With no projection the z part does not show;
/// the edge-on grid rises to a quarter from the top, and the axes start at (0.5, 0.5).
/// </summary>
public sealed class TranslateSample : MatrixScene
{
    Grid grid = null!;

    public override void Initialize() => grid = new Grid();

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        GL.Translate(0.5f, 0.5f, 0.5f);
        grid.Render();
    }
}
