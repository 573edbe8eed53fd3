using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.6 Lines, width and stipple: the left column is eight solid lines of growing width, the right
/// column the same lines with stipple pattern 0xAAAA repeated twice (2 pixels off, 2 on).
/// With <c>disableStipple: false</c> the closing <c>GL.Disable(LineStipple)</c> is "taken out", as the
/// book suggests: stipple stays enabled into the next frame, so from the second frame on the left
/// column is dashed too ("If you enable something, it will stay enabled... until YOU disable it!").
/// </summary>
public sealed class LinesStipple(bool disableStipple = true) : Game
{
    public override void Render()
    {
        float lineWidth = 0.5f;
        for (float lineY = 1.0f; lineY > -1.0f; lineY -= 0.25f)
        {
            GL.LineWidth(lineWidth);
            GL.Begin(PrimitiveType.Lines);
            GL.Vertex3(-0.9f, lineY, 0.0f);
            GL.Vertex3(-0.1f, lineY, 0.0f);
            GL.End();
            lineWidth += 1.0f;
        }

        lineWidth = 0.5f;
        GL.Enable(EnableCap.LineStipple);
        short pattern = Convert.ToInt16("AAAA", 16); // 1010 1010 1010 1010, low bit first: off, on, ...
        GL.LineStipple(2, pattern);
        for (float lineY = 1.0f; lineY > -1.0f; lineY -= 0.25f)
        {
            GL.LineWidth(lineWidth);
            GL.Begin(PrimitiveType.Lines);
            GL.Vertex3(0.1f, lineY, 0.0f);
            GL.Vertex3(0.9f, lineY, 0.0f);
            GL.End();
            lineWidth += 1.0f;
        }

        if (disableStipple)
            GL.Disable(EnableCap.LineStipple); // Try taking this out, see what happens!
    }
}
