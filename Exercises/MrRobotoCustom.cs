using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;
using Math_Implementation;
using GameFramework;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>mr-roboto-custom</c> (book 1.5.10.2 Make your own stack):
/// Replace OpenGL's matrix stack in Mr.Roboto with MatrixStack: stack.Push/Pop/Mul of Matrix4, and
/// GL.LoadMatrix(stack.OpenGL) before each DrawCube; the projection from Matrix4.Perspective.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check mr-roboto-custom</c> (see docs/exercises.md).
/// </summary>
[Exercise("mr-roboto-custom")]
public class MrRobotoCustomExercise : CustomGridScaffold
{
    public override void Update(float dTime)
    {
        // Animate with dTime only (never a clock), so the checker sees the same frames as the reference.
    }

    protected override void RenderScene(MatrixStack stack)
    {
        // Your scene here.
    }
}
