using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.9 Quadrilaterals and Polygons, the Sample: points, triangles, quads, triangle strips and a
/// triangle fan on a 4x4 grid each, in normalised device coordinates (no matrices are set).
/// The quads, strips and fan are drawn as outlines so their edges show.
/// </summary>
public sealed class Sample : Game
{
    public override void Render()
    {
        float scale = 0.125f;

        // Draw points
        float xOffset = -0.9f; // go close to the edge
        float yOffset = 0.9f;
        GL.PointSize(4.0f);
        GL.Begin(PrimitiveType.Points);
        for (int x = 0; x < 4; ++x)
            for (int y = 0; y < 4; ++y)
                GL.Vertex3(xOffset + x * scale, yOffset - y * scale, 0.0f);
        GL.End();

        // Draw triangles (note these are back facing!)
        xOffset = -0.25f;
        yOffset = 0.9f;
        GL.Begin(PrimitiveType.Triangles);
        for (int x = 0; x < 4; ++x)
        {
            for (int y = 0; y < 4; ++y)
            {
                GL.Vertex3(xOffset + x * scale, yOffset - y * scale, 0.0f);
                GL.Vertex3(xOffset + (x + 1) * scale, yOffset - y * scale, 0.0f);
                GL.Vertex3(xOffset + x * scale, yOffset - (y + 1) * scale, 0.0f);
            }
        }
        GL.End();

        // Everything below is drawn as outlines
        GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Line);

        // Draw quads
        xOffset = 0.9f;
        yOffset = 0.9f;
        GL.Begin(PrimitiveType.Quads);
        for (int x = 0; x < 4; ++x)
        {
            for (int y = 0; y < 4; ++y)
            {
                GL.Vertex3(xOffset - x * scale, yOffset - y * scale, 0.0f);
                GL.Vertex3(xOffset - (x + 1) * scale, yOffset - y * scale, 0.0f);
                GL.Vertex3(xOffset - (x + 1) * scale, yOffset - (y + 1) * scale, 0.0f);
                GL.Vertex3(xOffset - x * scale, yOffset - (y + 1) * scale, 0.0f);
            }
        }
        GL.End();

        // Draw triangle strips, one per column
        xOffset = 0.15f;
        yOffset = -0.5f;
        for (int x = 0; x < 4; ++x)
        {
            GL.Begin(PrimitiveType.TriangleStrip);
            for (int y = 0; y < 4; ++y)
            {
                GL.Vertex3(xOffset + x * scale, yOffset + y * scale, 0.0f);
                GL.Vertex3(xOffset + (x + 1) * scale, yOffset + y * scale, 0.0f);
                GL.Vertex3(xOffset + x * scale, yOffset + (y + 1) * scale, 0.0f);
                GL.Vertex3(xOffset + (x + 1) * scale, yOffset + (y + 1) * scale, 0.0f);
            }
            GL.End();
        }

        // Draw triangle fan (note this is back facing!)
        xOffset = -0.15f;
        yOffset = -0.5f;
        GL.Begin(PrimitiveType.TriangleFan);
        GL.Vertex3(xOffset, yOffset, 0.0f); // centre: the bottom-right corner
        for (int x = 5; x > 0; --x) // top edge
            GL.Vertex3(xOffset - (x - 1) * scale, yOffset + 4 * scale, 0.0f);
        for (int y = 5; y > 0; --y) // left edge
            GL.Vertex3(xOffset - 4 * scale, yOffset + (y - 1) * scale, 0.0f);
        GL.End();

        // Reset
        GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Fill);
    }
}
