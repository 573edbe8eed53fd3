using GameApplication.Chapters.C04_StatesAndPrimitives;
using GameHosting;
using OpenTK.Graphics.OpenGL;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.10 attributes: the scene's quads are filled after the wireframe model, and on a bare context what
/// PushAttrib and PopAttrib save and restore, and where the stack ends.</summary>
[TestOf(typeof(Attributes))]
public sealed class AttributesTests
{
    [Test]
    public void AttributesRestoreFillAfterTheWireframeModel()
    {
        var image = TestRender.Frame("attributes", 0);
        // Model centres at NDC (-0.5, 0.35) and (0.5, 0.35); quads at y -0.75..-0.35.
        Pixels.AssertColor(image, 100 + 12, 97 - 12, Pixels.CadetBlue, message: "inside a wireframe triangle");
        Pixels.AssertColor(image, 300 + 12, 97 - 12, Pixels.White, message: "inside a filled triangle");
        Pixels.AssertColor(image, 100, 232, Pixels.White, message: "quad after the wireframe model is filled");
        Pixels.AssertColor(image, 300, 232, Pixels.White, message: "quad after the filled model is filled");
    }

    [Test]
    public void PopAttribRestoresPolygonMode()
    {
        using var context = new OffscreenContext(64, 64);
        GL.PushAttrib(AttribMask.PolygonBit);
        GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Line);
        GL.PopAttrib();
        var modes = new int[2];
        GL.GetInteger(GetPName.PolygonMode, modes);
        Assert.That(modes, Is.EqualTo(new[] { (int)PolygonMode.Fill, (int)PolygonMode.Fill }));
    }

    [Test]
    public void PopAttribRestoresLineWidth()
    {
        using var context = new OffscreenContext(64, 64);
        GL.PushAttrib(AttribMask.LineBit);
        GL.LineWidth(5.0f);
        Assert.That(GL.GetFloat(GetPName.LineWidth), Is.EqualTo(5.0f));
        GL.PopAttrib();
        Assert.That(GL.GetFloat(GetPName.LineWidth), Is.EqualTo(1.0f));
    }

    [Test]
    public void PopAttribRestoresEnables()
    {
        using var context = new OffscreenContext(64, 64);
        GL.PushAttrib(AttribMask.EnableBit);
        GL.Enable(EnableCap.CullFace);
        GL.PopAttrib();
        Assert.That(GL.IsEnabled(EnableCap.CullFace), Is.False);
    }

    [Test]
    public void PopAttribRestoresPointSize()
    {
        using var context = new OffscreenContext(64, 64);
        GL.PushAttrib(AttribMask.PointBit);
        GL.PointSize(4.0f);
        GL.PopAttrib();
        Assert.That(GL.GetFloat(GetPName.PointSize), Is.EqualTo(1.0f));
    }

    [Test]
    public void PopAttribOnlyRestoresThePushedGroups()
    {
        using var context = new OffscreenContext(64, 64);
        GL.PushAttrib(AttribMask.PolygonBit);
        GL.LineWidth(3.0f);
        GL.PopAttrib();
        Assert.That(GL.GetFloat(GetPName.LineWidth), Is.EqualTo(3.0f), "line width is not in the polygon group");
    }

    [Test]
    public void PopAttribOnAnEmptyStackUnderflows()
    {
        using var context = new OffscreenContext(64, 64);
        GL.PopAttrib();
        Assert.That(GLCheck.Drain(), Is.EqualTo(new[] { ErrorCode.StackUnderflow }));
    }

    [Test]
    public void PushAttribPastTheMaximumDepthOverflows()
    {
        using var context = new OffscreenContext(64, 64);
        int depth = GL.GetInteger(GetPName.MaxAttribStackDepth);
        Assert.That(depth, Is.GreaterThanOrEqualTo(16));
        for (int i = 0; i < depth; i++) GL.PushAttrib(AttribMask.LineBit);
        Assert.That(GL.GetError(), Is.EqualTo(ErrorCode.NoError));
        GL.PushAttrib(AttribMask.LineBit);
        Assert.That(GLCheck.Drain(), Is.EqualTo(new[] { ErrorCode.StackOverflow }));
        for (int i = 0; i < depth; i++) GL.PopAttrib();
        Assert.That(GL.GetError(), Is.EqualTo(ErrorCode.NoError));
    }
}
