using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Exercises;

/// <summary>
/// Starter for the exercise <c>directional-three-lights</c> (book 1.6.5.1 Directional lights, On your own):
/// Add a third light (Light2) to the two-light scene: configure it to point straight left,
/// (1, 0, 0, 0), and be green.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check directional-three-lights</c> (see docs/exercises.md).
/// </summary>
[Exercise("directional-three-lights")]
public class DirectionalThreeLightsExercise : DirectionalTwoLights
{
    public override void Initialize()
    {
        base.Initialize(); // the two lights of the previous step
        // Your third light here.
    }
}
