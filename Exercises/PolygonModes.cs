using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>polygon-modes</c> (book 1.4.7 Polygons, On your own):
/// Draw five squares, not cubes, each with GL.Begin(PrimitiveType.Polygon) and four vertices, all within
/// -1..1 at z = 0. Give each square a different polygon mode, in this order: Front Line, Back Point,
/// FrontAndBack Fill, Back Line, FrontAndBack Line. See how the rendering changes.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check polygon-modes</c> (see docs/exercises.md).
/// </summary>
[Exercise("polygon-modes")]
public class PolygonModesExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
