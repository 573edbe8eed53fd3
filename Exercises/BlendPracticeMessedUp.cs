using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>blend-practice-messed-up</c> (book 1.7.1.2 Blend Practice solution):
/// Mess it up: draw the blended spheres in the order red, blue, green and see what goes wrong.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check blend-practice-messed-up</c> (see docs/exercises.md).
/// </summary>
[Exercise("blend-practice-messed-up")]
public class BlendPracticeMessedUpExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
