using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>mr-roboto-elbow</c> (book 1.5.9 Mr.Roboto):
/// Build Mr.Roboto (DrawRobot(-1, 1, 0): head, body, two arms, two legs with feet) and rotate every limb
/// about X by its angle; the angles swing between -20 and 20 degrees at 50 degrees a second.
/// The book shows the left arm; do the other three. The reference is seen from the robot's right side, where the
/// swing runs across the view, so this starter keeps that camera (<see cref="SetView"/>) instead of the book's.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check mr-roboto-elbow</c> (see docs/exercises.md).
/// </summary>
[Exercise("mr-roboto-elbow")]
public class MrRobotoElbowExercise : GridScaffold
{
    // From Mr.Roboto's right (+X), at his middle: the limbs turn about X, so they swing left and right on the screen.
    protected override void SetView() => LookAt(8.0f, 4.0f, 0.0f, 0.0f, 2.5f, 0.0f, 0.0f, 1.0f, 0.0f);

    public override void Update(float dTime)
    {
        // Animate with dTime only (never a clock), so the checker sees the same frames as the reference.
    }

    protected override void RenderScene()
    {
        // Your scene here.
    }
}
