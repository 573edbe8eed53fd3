using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.8 Viewport, pixel perfect: with the viewport the size of the window and
/// <c>GL.Ortho(0, width, height, 0, -1, 1)</c>, one unit is one pixel, x goes right and y goes down from
/// the top-left corner (bottom = height, top = 0). A square "from pixels 4 to 7" covers exactly pixels
/// 4..7; below it, a row of 1-pixel-wide bars 1 pixel apart, and a 100×50 rectangle at (20, 20).
/// </summary>
public sealed class PixelPerfect : MatrixScene
{
    public override void Render()
    {
        GL.Viewport(0, 0, Width, Height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        GL.Ortho(0, Width, Height, 0, -1, 1);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();

        GL.Begin(PrimitiveType.Quads);
        Rectangle(4, 4, 8, 8);        // pixels 4, 5, 6, 7
        Rectangle(20, 20, 120, 70);
        for (int i = 0; i < 20; ++i)
            Rectangle(20 + 2 * i, 80, 21 + 2 * i, 100); // every other column
        GL.End();
    }

    // Corners on pixel boundaries: the quad covers the pixels whose centres lie inside it.
    static void Rectangle(float left, float top, float right, float bottom)
    {
        GL.Vertex2(left, bottom);
        GL.Vertex2(right, bottom);
        GL.Vertex2(right, top);
        GL.Vertex2(left, top);
    }
}
