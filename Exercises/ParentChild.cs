using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>parent-child</c> (book 1.5.9.1 Parent Child):
/// To the sun, Mars, Phobos and Deimos hierarchy add Earth and its moon: push each child inside its
/// parent's frame.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check parent-child</c> (see docs/exercises.md).
/// </summary>
[Exercise("parent-child")]
public class ParentChildExercise : GridScaffold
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
