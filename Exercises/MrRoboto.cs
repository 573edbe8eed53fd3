using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>mr-roboto</c> (book 1.5.9 Mr.Roboto):
/// Complete Mr.Roboto's walk: give every limb a pivot (translate the limb's top to the origin, rotate,
/// translate back) so arms swing about the shoulders and legs about the hips.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check mr-roboto</c> (see docs/exercises.md).
/// </summary>
[Exercise("mr-roboto")]
public class MrRobotoExercise : GridScaffold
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
