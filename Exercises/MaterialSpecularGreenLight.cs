using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>material-specular-green-light</c> (book 1.6.7.3 Specular, On your own):
/// Give the three spheres a white material specular with shininess 0, 16 and 128, then make the
/// light's specular colour green.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check material-specular-green-light</c> (see docs/exercises.md).
/// </summary>
[Exercise("material-specular-green-light")]
public class MaterialSpecularGreenLightExercise : MaterialTestScene
{
    protected override void BeforeSphere(int index)
    {
        // Your material for sphere `index` (0, 1, 2) here.
    }
}
