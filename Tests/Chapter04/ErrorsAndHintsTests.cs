using GameApplication.Chapters.C04_StatesAndPrimitives;
using GameHosting;
using OpenTK.Graphics.OpenGL;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>
/// 1.4.2 errors and hints: the scene's two deliberate mistakes and the smoothed fan, and on a bare context the error
/// flag's rules the scene is written around (a bad call sets it and does nothing; while it is set a later error may
/// be dropped).
/// </summary>
[TestOf(typeof(ErrorsAndHints))]
public sealed class ErrorsAndHintsTests
{
    [Test]
    public void ErrorsAndHintsFindsBothDeliberateErrors()
    {
        var scene = new ErrorsAndHints();
        OffscreenHost.RenderFrame(() => scene, 0, 64, 64);
        Assert.That(scene.Found, Is.EqualTo(new[] { ErrorCode.InvalidValue, ErrorCode.InvalidOperation }));
    }

    /// <summary>Smoothing without blending draws the fan in two colours; blended, its edges are partly covered pixels
    /// between CadetBlue and white.</summary>
    [Test]
    public void ErrorsAndHintsFanHasSoftEdges()
    {
        var image = TestRender.Frame("errors-and-hints", 0);
        int white = 0, between = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
            {
                var (r, _, _, _) = image[x, y];
                if (r >= 250) white++;
                else if (r > Pixels.CadetBlue.R + 20) between++;
            }
        Assert.That(between, Is.GreaterThan(white / 2), $"{between} partly covered edge pixels beside {white} white ones: is the fan blended?");
    }

    [Test]
    public void HintIsReadBack()
    {
        using var context = new OffscreenContext(64, 64);
        GL.Hint(HintTarget.LineSmoothHint, HintMode.Nicest);
        Assert.That(GL.GetInteger(GetPName.LineSmoothHint), Is.EqualTo((int)HintMode.Nicest));
        GL.Hint(HintTarget.LineSmoothHint, HintMode.Fastest);
        Assert.That(GL.GetInteger(GetPName.LineSmoothHint), Is.EqualTo((int)HintMode.Fastest));
    }

    [Test]
    public void AStateCallInsideBeginEndIsAnInvalidOperation()
    {
        using var context = new OffscreenContext(64, 64);
        GL.Begin(PrimitiveType.Points);
        GL.Enable(EnableCap.CullFace);
        GL.End();
        Assert.That(GLCheck.Drain(), Is.EqualTo(new[] { ErrorCode.InvalidOperation }));
        Assert.That(GL.IsEnabled(EnableCap.CullFace), Is.False, "the offending call does nothing");
    }

    [Test]
    public void TheCStyleColourBitPassedToBeginIsAnInvalidEnum()
    {
        using var context = new OffscreenContext(64, 64);
        GL.Begin((PrimitiveType)0x4000); // GL_COLOR_BUFFER_BIT, the book's "Problem with C"
        GL.End();
        var errors = GLCheck.Drain();
        Assert.That(errors, Is.Not.Empty);
        Assert.That(errors[0], Is.EqualTo(ErrorCode.InvalidEnum));
    }

    [Test]
    public void WhileTheFlagIsSetALaterErrorIsNotRecorded()
    {
        // GL may keep one flag per kind of error; Mesa keeps a single one. Hence errors-and-hints reads
        // the flag after each suspect call.
        using var context = new OffscreenContext(64, 64);
        GL.LineWidth(0.0f);
        GL.Begin(PrimitiveType.Points);
        GL.Enable(EnableCap.CullFace);
        GL.End();
        Assert.That(GLCheck.Drain(), Is.EqualTo(new[] { ErrorCode.InvalidValue }));
    }

    [TestCase(0.0f)]
    [TestCase(-2.0f)]
    public void ANonPositiveSizeIsAnInvalidValue(float size)
    {
        using var context = new OffscreenContext(64, 64);
        GL.PointSize(size);
        Assert.That(GLCheck.Drain(), Is.EqualTo(new[] { ErrorCode.InvalidValue }), "PointSize");
        GL.LineWidth(size);
        Assert.That(GLCheck.Drain(), Is.EqualTo(new[] { ErrorCode.InvalidValue }), "LineWidth");
        Assert.That(GL.GetFloat(GetPName.PointSize), Is.EqualTo(1.0f), "the bad call did nothing");
        Assert.That(GL.GetFloat(GetPName.LineWidth), Is.EqualTo(1.0f), "the bad call did nothing");
    }
}
