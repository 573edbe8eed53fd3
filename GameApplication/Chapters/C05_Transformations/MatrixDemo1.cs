using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.10 Custom Matrices, MatrixDemo1 with GL's matrix functions: camera at (10, 4, 0) on +X looking
/// back at the origin, so screen-right is world -Z. A red cube at (-2, 1, 3), rotated 45° about X, at
/// half size; then the section's second cube, green, at (2, 2, -4), rotated 45° about Y.
/// <see cref="MatrixDemo1Custom"/> builds the same two model matrices itself.
/// </summary>
public sealed class MatrixDemo1 : MatrixScene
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

        GL.PushMatrix();
        GL.Color3(1.0f, 0.0f, 0.0f);
        GL.Translate(-2.0f, 1.0f, 3.0f);
        GL.Rotate(45.0f, 1.0f, 0.0f, 0.0f);
        GL.Scale(0.5f, 0.5f, 0.5f);
        DrawCube();
        GL.PopMatrix();

        GL.PushMatrix();
        GL.Color3(0.0f, 1.0f, 0.0f);
        GL.Translate(2.0f, 2.0f, -4.0f); // in view: at (5, 3, -4) the camera 5 units away cut it at the screen edge
        GL.Rotate(45.0f, 0.0f, 1.0f, 0.0f);
        GL.Scale(0.5f, 0.5f, 0.5f);
        DrawCube();
        GL.PopMatrix();
    }
}
