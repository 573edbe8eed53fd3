using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>textured-planes-ui</c> (book 1.8.12.1 Implementing a simple UI, On your own):
/// Render the world, clear depth, switch to a pixel-perfect orthographic projection and draw the UI from
/// Assets/ui_atlas.png: the health bar top-left, and Home, Help and FB anchored bottom-right.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check textured-planes-ui</c> (see docs/exercises.md).
/// </summary>
[Exercise("textured-planes-ui")]
public class TexturedPlanesUIExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
