using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>polygon-smooth</c> (book 1.4.7 Polygons, On your own):
/// Disable polygon smoothing (EnableCap.PolygonSmooth) and draw a triangle on the left; enable it and
/// draw one on the right. Use GL.IsEnabled to check the state. Smoothing writes each edge pixel's coverage
/// into alpha, so it shows only with blending (1.7): enable EnableCap.Blend with
/// GL.BlendFunc(SrcAlpha, OneMinusSrcAlpha) while you draw the smoothed triangle, and disable both after.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check polygon-smooth</c> (see docs/exercises.md).
/// </summary>
[Exercise("polygon-smooth")]
public class PolygonSmoothExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
