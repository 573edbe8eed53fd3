using GameApplication.Chapters.C05_Transformations;
using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Exercises;

/// <summary>
/// Starter for the exercise <c>scale-2</c> (book 1.5.4.3 Scale, On your own):
/// Make a ScaleSample that scales the grid by (2, 2, 2).
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check scale-2</c> (see docs/exercises.md).
/// </summary>
[Exercise("scale-2")]
public class Scale2Exercise : MatrixScene
{
    Grid grid = null!;

    public override void Initialize() => grid = new Grid();

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        // Your scale here, then draw the grid with grid.Render().
    }
}
