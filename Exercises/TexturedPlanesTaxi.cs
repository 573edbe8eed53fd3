using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>textured-planes-3-taxi</c> (book 1.8 Texture Mapping, TexturedPlanes On your own #1):
/// Load Assets/crazy_taxi.png into a texture, bind it before GL.Begin and give each vertex of the taxi
/// plane a UV so the picture is upright and not mirrored.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check textured-planes-3-taxi</c> (see docs/exercises.md).
/// </summary>
[Exercise("textured-planes-3-taxi")]
public class TexturedPlanesTaxiExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
