using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>box-demo</c> (book 1.5.5 Function Order):
/// After the grid, draw a red cube that is scaled to 0.05, rotated 73 degrees on Y and 45 degrees on X,
/// then moved by (0.20, 0, -0.25). Mind the order of the GL calls.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check box-demo</c> (see docs/exercises.md).
/// </summary>
[Exercise("box-demo")]
public class BoxDemoExercise : MatrixScene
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
