using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>scale-quarter</c> (book 1.5.4.3 Scale, On your own):
/// Scale the grid by (0.25, 0.25, 0.25).
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check scale-quarter</c> (see docs/exercises.md).
/// </summary>
[Exercise("scale-quarter")]
public class ScaleQuarterExercise : MatrixScene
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
