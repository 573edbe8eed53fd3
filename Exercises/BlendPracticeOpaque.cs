using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>blend-practice-opaque</c> (book 1.7.1.1 Blend Practice challenge):
/// A solid grid and three lit, opaque spheres seen from (0, 2, -7): green far, blue left, red near.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check blend-practice-opaque</c> (see docs/exercises.md).
/// </summary>
[Exercise("blend-practice-opaque")]
public class BlendPracticeOpaqueExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
