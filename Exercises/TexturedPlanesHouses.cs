using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>textured-planes-5-houses</c> (book 1.8 Texture Mapping, TexturedPlanes On your own #2):
/// Texture both house planes from the one atlas, Assets/houses.png, with normalised UVs (no blending yet).
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check textured-planes-5-houses</c> (see docs/exercises.md).
/// </summary>
[Exercise("textured-planes-5-houses")]
public class TexturedPlanesHousesExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
