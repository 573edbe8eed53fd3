using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>culling</c> (book 1.4.7 Polygons, Try it!):
/// Enable face culling and draw a counter-clockwise triangle: it shows. Then call GL.FrontFace(Cw):
/// it disappears. Let Space switch FrontFace between Ccw and Cw (Input.KeyPressed(Key.Space) in Update);
/// the checker presses Space once, at update 10.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check culling</c> (see docs/exercises.md).
/// </summary>
[Exercise("culling")]
public class CullingExercise : Game
{
    bool clockwise;

    public override void Update(float dTime)
    {
        if (Input.KeyPressed(Key.Space)) clockwise = !clockwise;
    }

    public override void Render()
    {
        // Your culling and your triangle here; use `clockwise` to choose GL.FrontFace.
    }
}
