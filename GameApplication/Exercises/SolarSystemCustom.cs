using GameApplication.Chapters.C05_Transformations;
using GameFramework;
using GameFramework.Exercises;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Exercises;

/// <summary>
/// Starter for the exercise <c>solar-system-custom</c> (book 1.5.11 Solar System):
/// The same solar system using only Matrix4 and MatrixStack; GL only gets finished matrices with
/// GL.LoadMatrix.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check solar-system-custom</c> (see docs/exercises.md).
/// </summary>
[Exercise("solar-system-custom")]
public class SolarSystemCustomExercise : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Matrix4.Perspective(60.0f, (float)width / (float)height, 0.01f, 1000.0f).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime)
    {
        // Animate with dTime only (never a clock), so the checker sees the same frames as the reference.
    }

    public override void Render()
    {
        var stack = new MatrixStack();
        stack.Load(Matrix4.LookAt(new Vector3(10.0f, 5.0f, 15.0f), new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f)));
        GL.LoadMatrix(stack.OpenGL);
        grid.Render();
        // Your scene here: stack.Push(), stack.Mul(...), GL.LoadMatrix(stack.OpenGL), draw, stack.Pop().
    }
}
