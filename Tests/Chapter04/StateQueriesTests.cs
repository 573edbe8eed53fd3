using GameApplication.Chapters.C04_StatesAndPrimitives;
using GameHosting;
using OpenTK.Graphics.OpenGL;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.1 state functions: the GL strings printed in Initialize, and the defaults the section's queries read.</summary>
// The print test reads what the scene prints with Console.SetOut, which is the whole process's.
[NonParallelizable]
[TestOf(typeof(StateQueries))]
public sealed class StateQueriesTests
{
    [Test]
    public void StateQueriesPrintVendorRendererAndVersionOnSeparateLines()
    {
        var output = new StringWriter();
        var previous = Console.Out;
        Console.SetOut(output);
        try { TestRender.Frame("state-queries", 0); }
        finally { Console.SetOut(previous); }
        var lines = output.ToString().Split('\n', StringSplitOptions.TrimEntries);
        Assert.That(lines.Length, Is.GreaterThanOrEqualTo(3));
        Assert.That(lines.Take(3), Has.All.Not.Empty);
        Assert.That(lines[2], Does.Match(@"^\d+\.\d+(\.\d+)?"), "the version string starts major.minor");
    }

    /// <summary>On a fresh context, so the defaults are GL's own.</summary>
    [Test]
    public void DefaultsAreTheOnesTheBookTeaches()
    {
        using var context = new OffscreenContext(64, 64);
        Assert.Multiple(() =>
        {
            Assert.That(GL.GetFloat(GetPName.PointSize), Is.EqualTo(1.0f), "point size");
            Assert.That(GL.IsEnabled(EnableCap.PointSmooth), Is.False, "point smooth");
            Assert.That(GL.GetFloat(GetPName.LineWidth), Is.EqualTo(1.0f), "line width");
            Assert.That(GL.IsEnabled(EnableCap.LineSmooth), Is.False, "line smooth");
            Assert.That(GL.IsEnabled(EnableCap.LineStipple), Is.False, "line stipple");
            Assert.That(GL.GetInteger(GetPName.LineStippleRepeat), Is.EqualTo(1), "stipple factor");
            Assert.That(GL.GetInteger(GetPName.LineStipplePattern) & 0xFFFF, Is.EqualTo(0xFFFF), "stipple pattern");
            var modes = new int[2];
            GL.GetInteger(GetPName.PolygonMode, modes);
            Assert.That(modes, Is.EqualTo(new[] { (int)PolygonMode.Fill, (int)PolygonMode.Fill }), "polygon mode front, back");
            Assert.That(GL.IsEnabled(EnableCap.CullFace), Is.False, "culling");
            Assert.That(GL.GetInteger(GetPName.CullFaceMode), Is.EqualTo((int)CullFaceMode.Back), "cull face mode");
            Assert.That(GL.GetInteger(GetPName.FrontFace), Is.EqualTo((int)FrontFaceDirection.Ccw), "front face");
            Assert.That(GL.IsEnabled(EnableCap.PolygonSmooth), Is.False, "polygon smooth");
            Assert.That(GL.GetInteger(GetPName.LineSmoothHint), Is.EqualTo((int)HintMode.DontCare), "line smooth hint");
            var colour = new float[4];
            GL.GetFloat(GetPName.CurrentColor, colour);
            Assert.That(colour, Is.EqualTo(new[] { 1f, 1f, 1f, 1f }), "current colour");
            Assert.That(GL.GetError(), Is.EqualTo(ErrorCode.NoError), "error flag");
        });
    }
}
