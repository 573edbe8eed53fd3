using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>point-light</c> (book 1.6.5.2 Point lights):
/// Light the scene with one yellow point light at (0.5, 1, 0.5), its position set after the view
/// matrix, with black ambient; render the floor subdivided 4 times so the light pool shows.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check point-light</c> (see docs/exercises.md).
/// </summary>
[Exercise("point-light")]
public class PointLightExercise : LightingScene
{
    public override void Initialize()
    {
        base.Initialize(); // the floor, depth test and culling
        // Your light here.
    }

    public override void Render()
    {
        LoadCamera();
        // Your light position here (after the view).
        grid.Render();
        RenderTorus();
        RenderSphere();
        RenderCube();
    }
}
