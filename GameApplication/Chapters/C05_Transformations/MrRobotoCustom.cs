using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.10.2 Make your own stack, "On your own": Mr.Roboto with GL's matrix stack replaced by our
/// <see cref="MatrixStack"/>. Every GL.Push/Pop/Translate/Rotate/Scale becomes stack.Push/Pop/Mul of a
/// Matrix4; GL no longer knows when we multiplied, so the top is loaded with GL.LoadMatrix before every
/// DrawCube. The projection is our Matrix4.Perspective. The picture equals <see cref="MrRoboto"/>'s.
/// </summary>
public sealed class MrRobotoCustom : MrRoboto
{
    public override void Render()
    {
        GL.Viewport(0, 0, Width, Height);
        GL.MatrixMode(MatrixMode.Projection);
        Matrix4 projection = Matrix4.Perspective(60.0f, (float)Width / (float)Height, 0.01f, 1000.0f);
        GL.LoadMatrix(projection.OpenGL);

        GL.MatrixMode(MatrixMode.Modelview);
        var stack = new MatrixStack();
        stack.Load(Matrix4.LookAt(new Vector3(10.0f, 5.0f, 15.0f), new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f)));
        GL.LoadMatrix(stack.OpenGL);
        grid.Render();
        DrawRobot(stack, -1.0f, 1.0f, 0.0f);
    }

    void DrawRobot(MatrixStack stack, float x, float y, float z)
    {
        stack.Push();
        stack.Mul(Matrix4.Translate(new Vector3(x, y, z)));

        GL.Color3(1.0f, 0.0f, 0.0f); // head
        stack.Push();
        stack.Mul(Matrix4.Translate(new Vector3(1.0f, 4.0f, 0.0f)) * Matrix4.Scale(new Vector3(0.5f, 0.5f, 0.5f)));
        GL.LoadMatrix(stack.OpenGL);
        DrawCube();
        stack.Pop();

        GL.Color3(0.0f, 1.0f, 0.0f); // body
        stack.Push();
        stack.Mul(Matrix4.Translate(new Vector3(1.0f, 2.5f, 0.0f)) * Matrix4.Scale(new Vector3(0.75f, 1.0f, 0.5f)));
        GL.LoadMatrix(stack.OpenGL);
        DrawCube();
        stack.Pop();

        GL.Color3(0.0f, 0.0f, 1.0f); // left arm
        DrawLimb(stack, 0.0f, 2.25f, leftArmRot, foot: false);
        GL.Color3(1.0f, 0.0f, 1.0f); // right arm
        DrawLimb(stack, 2.0f, 2.25f, rightArmRot, foot: false);
        GL.Color3(1.0f, 1.0f, 0.0f); // left leg and foot
        DrawLimb(stack, 0.5f, 0.5f, leftLegRot, foot: true);
        GL.Color3(0.0f, 1.0f, 1.0f); // right leg and foot
        DrawLimb(stack, 1.5f, 0.5f, rightLegRot, foot: true);

        stack.Pop();
    }

    static void DrawLimb(MatrixStack stack, float x, float y, float rotation, bool foot)
    {
        stack.Push();
        // Read right to left: scale the cube, move its top to the origin, rotate there, move it back, place it.
        Matrix4 unPivot = Matrix4.Translate(new Vector3(0.0f, 1.0f, 0.0f));
        Matrix4 pivot = Matrix4.Translate(new Vector3(0.0f, -1.0f, 0.0f));
        Matrix4 model = Matrix4.Translate(new Vector3(x, y, 0.0f)) * unPivot * Matrix4.AngleAxis(rotation, 1.0f, 0.0f, 0.0f)
                        * pivot * Matrix4.Scale(new Vector3(0.25f, 1.0f, 0.25f));
        stack.Mul(model);
        GL.LoadMatrix(stack.OpenGL);
        DrawCube();

        if (foot)
        {
            stack.Push();
            stack.Mul(Matrix4.Translate(new Vector3(0.0f, -1.0f, 1.0f)) * Matrix4.Scale(new Vector3(1.0f, 0.25f, 2.0f)));
            GL.LoadMatrix(stack.OpenGL);
            DrawCube();
            stack.Pop();
        }
        stack.Pop();
    }
}
