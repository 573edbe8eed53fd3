using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.3 OpenGL and Matrices: a grey grid on the X-Z plane and the three basis vectors of world space,
/// X red, Y green, Z blue, each one unit long. Every scene of the chapter draws it first as a baseline.
/// As in the book, each family has 40 lines at -10, -9.5, ... 9.5: there is no line at +10.
/// Leaves the current colour blue.
/// </summary>
public sealed class Grid
{
    public void Render()
    {
        GL.Color3(0.5f, 0.5f, 0.5f);
        GL.Begin(PrimitiveType.Lines);
        for (int x = 0; x < 40; ++x)
        {
            float xPos = x * 0.5f - 10.0f;
            GL.Vertex3(xPos, 0.0f, -10.0f);
            GL.Vertex3(xPos, 0.0f, 10.0f);
        }
        for (int z = 0; z < 40; ++z)
        {
            float zPos = z * 0.5f - 10.0f;
            GL.Vertex3(-10.0f, 0.0f, zPos);
            GL.Vertex3(10.0f, 0.0f, zPos);
        }
        GL.End();

        // The basis vectors, drawn after the grid so they lie on top of its centre lines.
        GL.Begin(PrimitiveType.Lines);
        GL.Color3(1.0f, 0.0f, 0.0f);
        GL.Vertex3(0.0f, 0.0f, 0.0f);
        GL.Vertex3(1.0f, 0.0f, 0.0f);
        GL.Color3(0.0f, 1.0f, 0.0f);
        GL.Vertex3(0.0f, 0.0f, 0.0f);
        GL.Vertex3(0.0f, 1.0f, 0.0f);
        GL.Color3(0.0f, 0.0f, 1.0f);
        GL.Vertex3(0.0f, 0.0f, 0.0f);
        GL.Vertex3(0.0f, 0.0f, 1.0f);
        GL.End();
    }
}
