using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.10.2 Make your own stack: the book's usage example with our <see cref="MatrixStack"/>. The view is
/// loaded onto the stack; each cube pushes, multiplies its model matrix T·R·S, loads the top into GL and
/// draws, then pops. The sub-cube is pushed while cube 2 is still on the stack, so it is relative to it.
/// The projection is our Matrix4.Perspective (the book's example calls it Projection). Grid and colours added as in
/// <see cref="OwnStack"/>, whose picture this equals.
/// </summary>
public sealed class OwnStackCustom : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Render() => Render(Width, Height);

    void Render(float width, float height)
    {
        GL.MatrixMode(MatrixMode.Projection);
        Matrix4 projection = Matrix4.Perspective(60.0f, width / height, 0.01f, 1000.0f);
        GL.LoadMatrix(projection.OpenGL);

        GL.MatrixMode(MatrixMode.Modelview);
        MatrixStack stack = new MatrixStack();
        Matrix4 view = Matrix4.LookAt(new Vector3(-5, 5, -2), new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        stack.Load(view);
        GL.LoadMatrix(stack.OpenGL);
        grid.Render();

        stack.Push(); // cube 1
        {
            GL.Color3(1.0f, 0.0f, 0.0f);
            stack.Mul(CubeModel());
            GL.LoadMatrix(stack.OpenGL);
            DrawCube();
        }
        stack.Pop();

        stack.Push(); // cube 2
        {
            GL.Color3(0.0f, 1.0f, 0.0f);
            stack.Mul(CubeModel(new Vector3(2.0f, 1.0f, -3.0f)));
            GL.LoadMatrix(stack.OpenGL);
            DrawCube();

            stack.Push(); // sub-cube, relative to cube 2
            {
                GL.Color3(0.0f, 0.0f, 1.0f);
                stack.Mul(CubeModel());
                GL.LoadMatrix(stack.OpenGL);
                DrawCube();
            }
            stack.Pop();
        }
        stack.Pop();
    }

    static Matrix4 CubeModel() => CubeModel(new Vector3(-2.0f, 1.0f, 3.0f));

    static Matrix4 CubeModel(Vector3 position)
    {
        Matrix4 scale = Matrix4.Scale(new Vector3(0.5f, 0.5f, 0.5f));
        Matrix4 rotation = Matrix4.AngleAxis(45.0f, 1.0f, 0.0f, 0.0f);
        Matrix4 translation = Matrix4.Translate(position);
        return translation * rotation * scale;
    }
}
