using GameApplication.Chapters.C05_Transformations;
using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Exercises;

/// <summary>
/// Starter for the exercise <c>mr-roboto-elbow</c> (book 1.5.9 Mr.Roboto):
/// Build Mr.Roboto (DrawRobot(-1, 1, 0): head, body, two arms, two legs with feet) and rotate every limb
/// about X by its angle; the angles swing between -20 and 20 degrees at 50 degrees a second.
/// The book shows the left arm; do the other three.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check mr-roboto-elbow</c> (see docs/exercises.md).
/// </summary>
[Exercise("mr-roboto-elbow")]
public class MrRobotoElbowExercise : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Update(float dTime)
    {
        // Animate with dTime only (never a clock), so the checker sees the same frames as the reference.
    }

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        Perspective(60.0f, (float)Width / (float)Height, 0.01f, 1000.0f);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        LookAt(10.0f, 5.0f, 15.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();
        // Your scene here.
    }
}
