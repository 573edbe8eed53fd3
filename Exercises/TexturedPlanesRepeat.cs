using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>textured-planes-repeat</c> (book 1.8.11 Texture Parameters, On your own):
/// Give the taxi plane UVs from -2 to 2 with Repeat on S and T.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check textured-planes-repeat</c> (see docs/exercises.md).
/// </summary>
[Exercise("textured-planes-repeat")]
public class TexturedPlanesRepeatExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
