using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.4.3 Scale, "On your own": the grid scaled uniformly. Scale 2 doubles the axes, which then run off
/// the screen; scale 0.25 shrinks them to an eighth of the screen's width (the grid still spans it).
/// </summary>
public sealed class ScaleSample(float scale) : MatrixScene
{
    Grid grid = null!;

    public override void Initialize() => grid = new Grid();

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        GL.Scale(scale, scale, scale);
        grid.Render();
    }
}
