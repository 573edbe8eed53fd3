using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>shading-triangle-flat</c> (book 1.6.2.1 On Your Own):
/// Take the smooth triangle (red, green and blue corners, camera at (0, 0, 30)) and change its shading
/// model from smooth to flat.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check shading-triangle-flat</c> (see docs/exercises.md).
/// </summary>
[Exercise("shading-triangle-flat")]
public class ShadingTriangleFlatExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
