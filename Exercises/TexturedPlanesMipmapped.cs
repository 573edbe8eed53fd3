using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>textured-planes-mipmapped</c> (book 1.8.10 Mip Mapping):
/// Follow along: add LinearMipmapLinear filtering and GL.GenerateMipmap to the TexturedPlanes textures.
/// The reference is S6 seen from (-21, 15, -21), three times the book's distance, so the textures are minified and the
/// mipmaps show.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check textured-planes-mipmapped</c> (see docs/exercises.md).
/// </summary>
[Exercise("textured-planes-mipmapped")]
public class TexturedPlanesMipmappedExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
