using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>rotate</c> (book 1.5.4.2 Rotation, On your own):
/// Make a RotateSample like TranslateSample: before drawing the grid, rotate 90 degrees about X, then
/// 180 degrees about Z.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check rotate</c> (see docs/exercises.md).
/// </summary>
[Exercise("rotate")]
public class RotateExercise : MatrixScene
{
    Grid grid = null!;

    public override void Initialize() => grid = new Grid();

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        // Your transformation here, before the grid.
        grid.Render();
    }
}
