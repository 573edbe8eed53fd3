using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>textured-planes-7-wrong-order</c> (book 1.8 Texture Mapping, TexturedPlanes On your own #2):
/// With blending on, draw the nearer house first and see the artifact.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check textured-planes-7-wrong-order</c> (see docs/exercises.md).
/// </summary>
[Exercise("textured-planes-7-wrong-order")]
public class TexturedPlanesWrongOrderExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
