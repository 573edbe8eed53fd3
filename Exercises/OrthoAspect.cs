using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>ortho-aspect</c> (book 1.5.7 Projections):
/// Project the grid and a red cube at the origin (seen from (0.5, 0.5, 0.5)) with
/// GL.Ortho(-10, 10, -10, 10, -100, 100); then multiply left and right by the aspect ratio
/// (width / height) so the cube keeps its shape. Let A switch the correction off and on
/// (the checker presses A once, at update 10).
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check ortho-aspect</c> (see docs/exercises.md).
/// </summary>
[Exercise("ortho-aspect")]
public class OrthoAspectExercise : MatrixScene
{
    Grid grid = null!;
    bool useAspect = true;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Update(float dTime)
    {
        if (Input.KeyPressed(Key.A)) useAspect = !useAspect;
    }

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        // Your orthographic projection here (with the aspect ratio when useAspect is true).
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        // Your view, grid and cube here.
    }
}
