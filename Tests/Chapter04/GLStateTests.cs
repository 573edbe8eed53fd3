using GameApplication.Chapters.C04_StatesAndPrimitives;
using GameHosting;
using OpenTK.Graphics.OpenGL;

namespace Tests.Chapter04;

/// <summary>
/// 1.4 on a bare context: the state defaults the section teaches (1.4.1), the attribute stack
/// (1.4.10) and the error flag (1.4.2, §4). Each test gets a fresh context, so defaults are GL's own.
/// </summary>
public class GLStateTests
{
    OffscreenContext context = null!;

    [SetUp] public void Open() => context = new OffscreenContext(64, 64);
    [TearDown] public void Close() => context.Dispose();

    static List<ErrorCode> DrainErrors()
    {
        var errors = new List<ErrorCode>();
        for (var e = GL.GetError(); e != ErrorCode.NoError; e = GL.GetError()) errors.Add(e);
        return errors;
    }

    [Test]
    public void DefaultsAreTheOnesTheBookTeaches()
    {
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

    [Test]
    public void HintIsReadBack()
    {
        GL.Hint(HintTarget.LineSmoothHint, HintMode.Nicest);
        Assert.That(GL.GetInteger(GetPName.LineSmoothHint), Is.EqualTo((int)HintMode.Nicest));
        GL.Hint(HintTarget.LineSmoothHint, HintMode.Fastest);
        Assert.That(GL.GetInteger(GetPName.LineSmoothHint), Is.EqualTo((int)HintMode.Fastest));
    }

    [Test]
    public void StippleIsReadBackAsTheBookQueriesIt()
    {
        GL.LineStipple(2, Convert.ToInt16("FAFA", 16));
        var (factor, pattern) = StipplePattern.QueryStipple();
        Assert.That(factor, Is.EqualTo(2));
        Assert.That((ushort)pattern, Is.EqualTo(0xFAFA));
    }

    [Test]
    public void PopAttribRestoresPolygonMode()
    {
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
        GL.PushAttrib(AttribMask.LineBit);
        GL.LineWidth(5.0f);
        Assert.That(GL.GetFloat(GetPName.LineWidth), Is.EqualTo(5.0f));
        GL.PopAttrib();
        Assert.That(GL.GetFloat(GetPName.LineWidth), Is.EqualTo(1.0f));
    }

    [Test]
    public void PopAttribRestoresEnables()
    {
        GL.PushAttrib(AttribMask.EnableBit);
        GL.Enable(EnableCap.CullFace);
        GL.PopAttrib();
        Assert.That(GL.IsEnabled(EnableCap.CullFace), Is.False);
    }

    [Test]
    public void PopAttribRestoresPointSize()
    {
        GL.PushAttrib(AttribMask.PointBit);
        GL.PointSize(4.0f);
        GL.PopAttrib();
        Assert.That(GL.GetFloat(GetPName.PointSize), Is.EqualTo(1.0f));
    }

    [Test]
    public void PopAttribOnlyRestoresThePushedGroups()
    {
        GL.PushAttrib(AttribMask.PolygonBit);
        GL.LineWidth(3.0f);
        GL.PopAttrib();
        Assert.That(GL.GetFloat(GetPName.LineWidth), Is.EqualTo(3.0f), "line width is not in the polygon group");
    }

    [Test]
    public void PopAttribOnAnEmptyStackUnderflows()
    {
        GL.PopAttrib();
        Assert.That(DrainErrors(), Is.EqualTo(new[] { ErrorCode.StackUnderflow }));
    }

    [Test]
    public void PushAttribPastTheMaximumDepthOverflows()
    {
        int depth = GL.GetInteger(GetPName.MaxAttribStackDepth);
        Assert.That(depth, Is.GreaterThanOrEqualTo(16));
        for (int i = 0; i < depth; i++) GL.PushAttrib(AttribMask.LineBit);
        Assert.That(GL.GetError(), Is.EqualTo(ErrorCode.NoError));
        GL.PushAttrib(AttribMask.LineBit);
        Assert.That(DrainErrors(), Is.EqualTo(new[] { ErrorCode.StackOverflow }));
        for (int i = 0; i < depth; i++) GL.PopAttrib();
        Assert.That(GL.GetError(), Is.EqualTo(ErrorCode.NoError));
    }

    [Test]
    public void AStateCallInsideBeginEndIsAnInvalidOperation()
    {
        GL.Begin(PrimitiveType.Points);
        GL.Enable(EnableCap.CullFace);
        GL.End();
        Assert.That(DrainErrors(), Is.EqualTo(new[] { ErrorCode.InvalidOperation }));
        Assert.That(GL.IsEnabled(EnableCap.CullFace), Is.False, "the offending call does nothing");
    }

    [Test]
    public void TheCStyleColourBitPassedToBeginIsAnInvalidEnum()
    {
        GL.Begin((PrimitiveType)0x4000); // GL_COLOR_BUFFER_BIT, the book's "Problem with C"
        GL.End();
        var errors = DrainErrors();
        Assert.That(errors, Is.Not.Empty);
        Assert.That(errors[0], Is.EqualTo(ErrorCode.InvalidEnum));
    }

    [Test]
    public void WhileTheFlagIsSetALaterErrorIsNotRecorded()
    {
        // GL may keep one flag per kind of error; Mesa keeps a single one. Hence errors-and-hints reads
        // the flag after each suspect call.
        GL.LineWidth(0.0f);
        GL.Begin(PrimitiveType.Points);
        GL.Enable(EnableCap.CullFace);
        GL.End();
        Assert.That(DrainErrors(), Is.EqualTo(new[] { ErrorCode.InvalidValue }));
    }

    [TestCase(0.0f)]
    [TestCase(-2.0f)]
    public void ANonPositiveSizeIsAnInvalidValue(float size)
    {
        GL.PointSize(size);
        Assert.That(DrainErrors(), Is.EqualTo(new[] { ErrorCode.InvalidValue }), "PointSize");
        GL.LineWidth(size);
        Assert.That(DrainErrors(), Is.EqualTo(new[] { ErrorCode.InvalidValue }), "LineWidth");
        Assert.That(GL.GetFloat(GetPName.PointSize), Is.EqualTo(1.0f), "the bad call did nothing");
        Assert.That(GL.GetFloat(GetPName.LineWidth), Is.EqualTo(1.0f), "the bad call did nothing");
    }
}
