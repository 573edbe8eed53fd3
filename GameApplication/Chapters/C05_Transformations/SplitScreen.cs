using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.8 Viewport, split screen: the left half of the window is player 1's viewport, the right half
/// player 2's, each rendered with its own camera and a projection using the viewport's aspect ratio (not
/// the window's). The scene is the grid and three cubes: red at the origin, green along +X, blue along +Z.
/// </summary>
public sealed class SplitScreen : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Render()
    {
        int half = Width / 2;
        float aspect = (float)half / (float)Height;

        GL.Viewport(0, 0, half, Height);
        RenderPlayer(aspect, 10.0f, 10.0f, 10.0f);

        GL.Viewport(half, 0, Width - half, Height);
        RenderPlayer(aspect, -8.0f, 6.0f, 6.0f); // far enough that the blue cube stays inside the half

        GL.Viewport(0, 0, Width, Height);
    }

    void RenderPlayer(float aspect, float eyeX, float eyeY, float eyeZ)
    {
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        Perspective(60.0f, aspect, 0.1f, 100.0f);

        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        LookAt(eyeX, eyeY, eyeZ, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();

        DrawBox(0.0f, 0.5f, 0.0f, 1.0f, 0.0f, 0.0f);
        DrawBox(3.0f, 0.5f, 0.0f, 0.0f, 1.0f, 0.0f);
        DrawBox(0.0f, 0.5f, 3.0f, 0.0f, 0.0f, 1.0f);
    }

    static void DrawBox(float x, float y, float z, float r, float g, float b)
    {
        GL.PushMatrix();
        GL.Translate(x, y, z);
        GL.Scale(0.5f, 0.5f, 0.5f);
        GL.Color3(r, g, b);
        DrawCube();
        GL.PopMatrix();
    }
}
