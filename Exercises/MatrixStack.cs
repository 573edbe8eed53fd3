using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>matrix-stack</c> (book 1.5.6 Matrix Stacks, On your own):
/// Render three cubes, red, blue and green, at different places, each between GL.PushMatrix and
/// GL.PopMatrix (scale 0.05 or less, translations under 0.5).
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check matrix-stack</c> (see docs/exercises.md).
/// </summary>
[Exercise("matrix-stack")]
public class MatrixStackExercise : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
    }

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        LookAt(0.5f, 0.5f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();
        // Your cubes here (DrawCube draws one from -1 to 1).
    }
}
