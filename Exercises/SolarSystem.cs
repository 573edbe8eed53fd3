using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>solar-system</c> (book 1.5.11 Solar System):
/// A grid, one stationary sun, two planets circling it, each with a moon circling the planet, using
/// only OpenGL's matrix functions.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check solar-system</c> (see docs/exercises.md).
/// </summary>
[Exercise("solar-system")]
public class SolarSystemExercise : GridScaffold
{
    public override void Update(float dTime)
    {
        // Animate with dTime only (never a clock), so the checker sees the same frames as the reference.
    }

    protected override void RenderScene()
    {
        // Your scene here.
    }
}
