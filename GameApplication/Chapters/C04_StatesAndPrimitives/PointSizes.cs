using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.5 Points, modifying point size: eight points along the horizontal middle, from the left edge,
/// each one bigger. Without smoothing the sizes 0.5, 1.5, ... 7.5 round to whole pixels.
/// </summary>
public sealed class PointSizes : Game
{
    public override void Render()
    {
        float pointSize = 0.5f;
        for (float pointPosition = -1.0f; pointPosition < 1.0f; pointPosition += 0.25f)
        {
            GL.PointSize(pointSize);
            GL.Begin(PrimitiveType.Points);
            GL.Vertex3(pointPosition, 0.0f, 0.0f);
            GL.End();
            pointSize += 1.0f;
        }
    }
}
