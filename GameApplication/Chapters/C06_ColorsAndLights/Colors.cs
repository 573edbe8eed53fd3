using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>
/// 1.6.1 Using Colors: RGBA colours from 0 to 1, unlit, in normalised device coordinates. A white bar runs
/// behind three squares: one set with <c>GL.Color3</c> (alpha 1), one with <c>GL.Color4</c> and alpha 0.25 —
/// still opaque, because alpha does nothing without blending — and one whose primary colour (0.5, 0, 0) is
/// summed with a secondary colour (0, 0, 0.5) by <c>EnableCap.ColorSum</c>, giving purple.
/// </summary>
public sealed class UsingColors : Game
{
    public override void Render()
    {
        // The bar behind the squares.
        GL.Color3(1.0f, 1.0f, 1.0f);
        Quad(-0.9f, -0.1f, 0.9f, 0.1f);

        GL.Color3(1.0f, 0.5f, 0.0f);
        Quad(-0.85f, -0.3f, -0.35f, 0.3f);

        GL.Color4(0.0f, 0.5f, 1.0f, 0.25f);
        Quad(-0.25f, -0.3f, 0.25f, 0.3f);

        GL.Enable(EnableCap.ColorSum);
        GL.Color3(0.5f, 0.0f, 0.0f);
        GL.SecondaryColor3(0.0f, 0.0f, 0.5f);
        Quad(0.35f, -0.3f, 0.85f, 0.3f);
        GL.Disable(EnableCap.ColorSum);
    }

    /// <summary>A counter-clockwise quad; there is no depth test, so later quads draw over earlier ones.</summary>
    static void Quad(float left, float bottom, float right, float top)
    {
        GL.Begin(PrimitiveType.Quads);
        GL.Vertex2(left, bottom);
        GL.Vertex2(right, bottom);
        GL.Vertex2(right, top);
        GL.Vertex2(left, top);
        GL.End();
    }
}

/// <summary>
/// 1.6.2 Shading: the section's triangle, one colour per vertex (red top, green left, blue right), drawn
/// twice: smooth (Gouraud: the colours blend) on the left and flat on the right, where the whole triangle
/// takes the colour of its last vertex, blue.
/// </summary>
public sealed class ShadingModels : Game
{
    public override void Render()
    {
        GL.PushMatrix();
        GL.Translate(-0.5f, -0.25f, 0.0f);
        GL.ShadeModel(ShadingModel.Smooth);
        Triangle();
        GL.PopMatrix();

        GL.PushMatrix();
        GL.Translate(0.5f, -0.25f, 0.0f);
        GL.ShadeModel(ShadingModel.Flat);
        Triangle();
        GL.PopMatrix();
        GL.ShadeModel(ShadingModel.Smooth);
    }

    static void Triangle()
    {
        GL.Begin(PrimitiveType.Triangles);
        GL.Color3(1.0f, 0.0f, 0.0f);
        GL.Vertex3(0.0f, 0.5f, 0.0f);
        GL.Color3(0.0f, 1.0f, 0.0f);
        GL.Vertex3(-0.5f, 0.0f, 0.0f);
        GL.Color3(0.0f, 0.0f, 1.0f);
        GL.Vertex3(0.5f, 0.0f, 0.0f);
        GL.End();
    }
}

/// <summary>
/// 1.6.2.1 On Your Own: a big triangle in front of a camera at (0, 0, 30) with a 60° perspective, red at the
/// right angle (bottom left), green bottom right, blue at the top, behind the grid (z = -5). Smooth by default;
/// the exercise switches it to flat, which paints the whole triangle blue (its last vertex). The grid is seen
/// edge-on: its lines nearer than the triangle, and the green Y axis, stay in front of it, as in the book's
/// screenshot.
/// </summary>
public sealed class ShadingTriangle(ShadingModel shading = ShadingModel.Smooth) : Game
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        // The listing never enables it, but its picture needs it: without it the triangle, drawn last,
        // paints over the grid lines and the Y axis in front of it.
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height); // the host has set the viewport to the whole window
        float aspect = (float)width / height;
        GL.MatrixMode(MatrixMode.Projection);
        Matrix4 perspective = Matrix4.Perspective(60, aspect, 0.01f, 1000.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
    }

    public override void Render()
    {
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(0, 0, 30), new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        GL.LoadMatrix(lookAt.OpenGL);
        grid.Render();
        GL.ShadeModel(shading);
        GL.Begin(PrimitiveType.Triangles);
        GL.Color3(1.0f, 0.0f, 0.0f);
        GL.Vertex3(-10.0f, -10.0f, -5.0f);
        GL.Color3(0.0f, 1.0f, 0.0f);
        GL.Vertex3(20.0f, -10.0f, -5.0f);
        GL.Color3(0.0f, 0.0f, 1.0f);
        GL.Vertex3(-10.0f, 20.0f, -5.0f);
        GL.End();
    }
}
