using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;
using Math_Implementation;
using GameFramework;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>solar-system-custom</c> (book 1.5.11 Solar System):
/// The same solar system using only Matrix4 and MatrixStack; GL only gets finished matrices with
/// GL.LoadMatrix.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check solar-system-custom</c> (see docs/exercises.md).
/// </summary>
[Exercise("solar-system-custom")]
public class SolarSystemCustomExercise : CustomGridScaffold
{
    public override void Update(float dTime)
    {
        // Animate with dTime only (never a clock), so the checker sees the same frames as the reference.
    }

    protected override void RenderScene(MatrixStack stack)
    {
        // Your scene here.
    }
}
