using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.2 Errors and Hints. A bad value sets GL's error flag and the call does nothing; no exception is
/// thrown. Initialize makes two mistakes on purpose and after each reads the flag until it says NoError
/// (it is sticky) and prints what it found. Render asks for the nicest line smoothing and draws a fan of
/// smoothed, blended 2-px lines; whether the hint changes anything is up to the implementation.
/// </summary>
public sealed class ErrorsAndHints : Game
{
    /// <summary>The errors Initialize found, in the order GL reported them.</summary>
    public List<ErrorCode> Found { get; } = [];

    public override void Initialize()
    {
        GL.LineWidth(0.0f);                 // a width must be positive: InvalidValue
        ReadErrors("LineWidth(0)");

        GL.Begin(PrimitiveType.Points);
        GL.Enable(EnableCap.CullFace);      // not allowed between Begin and End: InvalidOperation
        GL.End();
        ReadErrors("Enable inside Begin/End");

        GL.Hint(HintTarget.LineSmoothHint, HintMode.Nicest); // a few smooth lines: ask for quality
        Console.WriteLine($"line smooth hint: {(HintMode)GL.GetInteger(GetPName.LineSmoothHint)}");
    }

    // The flag is sticky, and while it is set GL may drop later errors: read it after each suspect call,
    // until it says NoError.
    void ReadErrors(string what)
    {
        for (ErrorCode error = GL.GetError(); error != ErrorCode.NoError; error = GL.GetError())
        {
            Found.Add(error);
            Console.WriteLine($"GL error after {what}: {error}");
        }
    }

    public override void Render()
    {
        // Smoothing writes each edge pixel's coverage to alpha; only blending turns that into a soft edge
        // (as line-smooth shows in 1.4.6): without it the fan is drawn in two colours, jagged.
        GL.Enable(EnableCap.LineSmooth);
        GL.Enable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
        GL.LineWidth(2.0f);
        GL.Begin(PrimitiveType.Lines);
        for (int i = 0; i < 8; ++i)
        {
            double angle = i * Math.PI / 8.0;
            GL.Vertex3(0.0f, -0.8f, 0.0f);
            GL.Vertex3(0.9f * (float)Math.Cos(angle), -0.8f + 1.5f * (float)Math.Sin(angle), 0.0f);
        }
        GL.End();
        GL.LineWidth(1.0f);
        GL.BlendFunc(BlendingFactorSrc.One, BlendingFactorDest.Zero);
        GL.Disable(EnableCap.Blend);
        GL.Disable(EnableCap.LineSmooth);
    }
}
