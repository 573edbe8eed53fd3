using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.6 Lines, stipple: "alternating dashes and dots". 0xFAFA is 1111 1010 1111 1010; GL reads the low
/// bit first, so the line draws 0101 1111 0101 1111, each bit twice (factor 2): the 32-pixel pattern
/// is a 16-pixel dash-dot twice over, 2 off, 2 on, 2 off, 10 on.
/// <see cref="QueryStipple"/> reads the factor and pattern back with GetInteger, as the book does.
/// </summary>
public sealed class StipplePattern : Game
{
    public override void Render()
    {
        GL.Enable(EnableCap.LineStipple);
        short pattern = Convert.ToInt16("FAFA", 16);
        GL.LineStipple(2, pattern); // Draw the pattern as 0101 1111 0101 1111
        GL.LineWidth(3.0f);         // wide enough to see the dashes
        GL.Begin(PrimitiveType.Lines);
        GL.Vertex3(-0.9f, 0.0f, 0.0f);
        GL.Vertex3(0.9f, 0.0f, 0.0f);
        GL.End();
        GL.LineWidth(1.0f);
        GL.Disable(EnableCap.LineStipple);
    }

    /// <summary>The stipple state as GL reports it: factor and pattern (book 1.4.6 query snippet).</summary>
    public static (int Factor, short Pattern) QueryStipple()
    {
        int factor = GL.GetInteger(GetPName.LineStippleRepeat);
        short pattern = (short)GL.GetInteger(GetPName.LineStipplePattern);
        return (factor, pattern);
    }
}
