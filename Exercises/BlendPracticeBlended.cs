using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>blend-practice-blended</c> (book 1.7.1.1 Blend Practice challenge):
/// The three spheres again; make blue 25% and red 50% transparent (blending on, GL.Color4 alphas
/// 1, 0.25, 0.5).
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check blend-practice-blended</c> (see docs/exercises.md).
/// </summary>
[Exercise("blend-practice-blended")]
public class BlendPracticeBlendedExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
