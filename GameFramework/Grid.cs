using OpenTK.Graphics.OpenGL;

namespace GameFramework;

/// <summary>
/// 1.5.3 OpenGL and Matrices: a grey grid on the X-Z plane and the three basis vectors of world space,
/// X red, Y green, Z blue, each one unit long. Every scene of the chapter draws it first as a baseline, and
/// the later chapters keep using it. As in the book, each family has 40 lines at -10, -9.5, ... 9.5: there
/// is no line at +10. Leaves the current colour blue.
/// 1.6.5 "Grid changes" adds the solid floor (<see cref="RenderSolid"/>), split into 4^subdiv quads so
/// per-vertex lighting can show a light pool (the Point Light section's <c>SubdivideQuad</c>).
/// </summary>
public sealed class Grid
{
    public bool RenderSolid = false;

    public Grid() { RenderSolid = false; }

    public Grid(bool solid) { RenderSolid = solid; }

    /// <summary>How much nearer the axes are drawn, as a fraction of the depth range: 64 steps of a 24-bit buffer.</summary>
    const double AxesDepthOffset = 64.0 / (1 << 24);

    public void Render(int subdiv = 0)
    {
        if (RenderSolid)
        {
            // 1.6.5: the floor sits just under the lines, facing +Y.
            GL.Color3(0.4f, 0.4f, 0.4f);
            Primitives.DrawPlane(10.0f, -0.01f, subdiv);
        }

        // No normal is set: in a lit scene the lines take the current one (the floor's +Y), as the book's do.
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

        // The X and Z axes lie on the lines x = 0 and z = 0 at the same depth, so under the default GL_LESS a
        // depth-tested scene would reject them, and LEQUAL is not enough: the two depths are interpolated from
        // different end points and differ in the last bits. A depth range a hair nearer (a few millionths of
        // the depth buffer, far less than any surface's distance from the axes) lets them win (see errata).
        GL.PushAttrib(AttribMask.ViewportBit);
        GL.DepthRange(0.0, 1.0 - AxesDepthOffset);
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
        GL.PopAttrib();
    }
}
