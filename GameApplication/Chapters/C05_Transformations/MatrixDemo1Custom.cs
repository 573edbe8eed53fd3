using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.10 Custom Matrices: MatrixDemo1 with each cube's model matrix built from our own Matrix4 as
/// translation · rotation · scale ("SRT: scale first, rotate second, translate last!"), transposed to GL's
/// column order and multiplied onto the modelview with GL.MultMatrix. The picture equals
/// <see cref="MatrixDemo1"/>'s.
/// </summary>
public sealed class MatrixDemo1Custom : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Render()
    {
        GL.Viewport(0, 0, Width, Height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        Perspective(60.0f, (float)Width / (float)Height, 0.01f, 1000.0f);

        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        LookAt(10.0f, 4.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();

        GL.Color3(1.0f, 0.0f, 0.0f);
        GL.PushMatrix();
        {
            Matrix4 scale = Matrix4.Scale(new Vector3(0.5f, 0.5f, 0.5f));
            Matrix4 rotation = Matrix4.AngleAxis(45.0f, 1.0f, 0.0f, 0.0f);
            Matrix4 translation = Matrix4.Translate(new Vector3(-2, 1, 3));
            Matrix4 model = translation * rotation * scale; // SRT: scale first, rotate second, translate last!
            GL.MultMatrix(Matrix4.Transpose(model).Matrix); // Remember to transpose your matrix!
            DrawCube();
        }
        GL.PopMatrix();

        GL.Color3(0.0f, 1.0f, 0.0f);
        GL.PushMatrix();
        {
            Matrix4 scale = Matrix4.Scale(new Vector3(0.5f, 0.5f, 0.5f));
            Matrix4 rotation = Matrix4.AngleAxis(45.0f, 0.0f, 1.0f, 0.0f);
            Matrix4 translation = Matrix4.Translate(new Vector3(2, 2, -4));
            Matrix4 model = translation * rotation * scale;
            GL.MultMatrix(Matrix4.Transpose(model).Matrix);
            DrawCube();
        }
        GL.PopMatrix();
    }
}
