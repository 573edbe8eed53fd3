using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>material-specular-colour</c> (book 1.6.7.3 Specular, On your own):
/// Keep part 1's green specular light (the light's specular green after base.Initialize()), then give
/// all three spheres shininess 16 and material specular black, 0.5 grey and white.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check material-specular-colour</c> (see docs/exercises.md).
/// </summary>
[Exercise("material-specular-colour")]
public class MaterialSpecularColourExercise : MaterialTestScene
{
    protected override void BeforeSphere(int index)
    {
        // Your material for sphere `index` (0, 1, 2) here.
    }
}
