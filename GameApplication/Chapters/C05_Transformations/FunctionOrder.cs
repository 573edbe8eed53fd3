using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.5 Function Order: matrix multiplication is not commutative. Left half: the box demo's calls in the
/// right order (Translate, Rotate X, Rotate Y, Scale), so the cube is scaled, rotated, then moved to
/// (0.2, 0, -0.25). Right half: the same four calls reversed (Scale, Rotate Y, Rotate X, Translate):
/// now the translation is applied to the vertices first and then rotated and scaled with them, so the
/// cube ends up 0.05 × as far out, next to the origin. The cube is drawn 0.15 in size so it shows; each
/// half is its own square viewport.
/// </summary>
public sealed class FunctionOrder : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        // No depth test, as in the book until Mr.Roboto (1.5.9): with no projection, NDC z is eye z unflipped,
        // so under GL_LESS the farther surface would win. Later drawing simply covers earlier drawing.
    }

    public override void Render()
    {
        int half = Width / 2;
        for (int side = 0; side < 2; ++side)
        {
            // A square viewport: with no projection the -1..1 box fills it, so a half-width, full-height one would
            // squash the picture 2:1.
            GL.Viewport(side * half, (Height - half) / 2, half, half);
            GL.MatrixMode(MatrixMode.Modelview);
            GL.LoadIdentity();
            LookAt(0.5f, 0.5f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
            grid.Render();

            if (side == 0)
            {
                GL.Translate(0.20f, 0.0f, -0.25f);
                GL.Rotate(45.0f, 1.0f, 0.0f, 0.0f);
                GL.Rotate(73.0f, 0.0f, 1.0f, 0.0f);
                GL.Scale(0.15f, 0.15f, 0.15f);
            }
            else
            {
                GL.Scale(0.15f, 0.15f, 0.15f);
                GL.Rotate(73.0f, 0.0f, 1.0f, 0.0f);
                GL.Rotate(45.0f, 1.0f, 0.0f, 0.0f);
                GL.Translate(0.20f, 0.0f, -0.25f);
            }
            GL.Color3(1.0f, 0.0f, 0.0f);
            DrawCube();
        }
        GL.Viewport(0, 0, Width, Height);
    }
}
