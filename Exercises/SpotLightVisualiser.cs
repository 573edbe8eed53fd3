using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>spot-light-visualiser</c> (book 1.6.5.3 Spot lights):
/// Make the spot light of the section (cutoff 15, exponent 5, pointing down) and draw where it is:
/// a small unlit yellow sphere at (0, 3, 3) and a 1.25-unit line along its direction.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check spot-light-visualiser</c> (see docs/exercises.md).
/// </summary>
[Exercise("spot-light-visualiser")]
public class SpotLightVisualiserExercise : LightingScene
{
    public override void Initialize()
    {
        base.Initialize(); // the floor, depth test and culling
        // Your spot light here.
    }

    public override void Render()
    {
        base.Render(); // camera, floor and objects
        // Your light's sphere and line here.
    }
}
