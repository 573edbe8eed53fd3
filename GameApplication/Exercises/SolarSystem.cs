using GameApplication.Chapters.C05_Transformations;
using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Exercises;

/// <summary>
/// Starter for the exercise <c>solar-system</c> (book 1.5.11 Solar System):
/// A grid, one stationary sun, two planets circling it, each with a moon circling the planet, using
/// only OpenGL's matrix functions.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check solar-system</c> (see docs/exercises.md).
/// </summary>
[Exercise("solar-system")]
public class SolarSystemExercise : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Update(float dTime)
    {
        // Animate with dTime only (never a clock), so the checker sees the same frames as the reference.
    }

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        Perspective(60.0f, (float)Width / (float)Height, 0.01f, 1000.0f);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        LookAt(10.0f, 5.0f, 15.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();
        // Your scene here.
    }
}
