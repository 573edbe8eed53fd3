using GameApplication.Chapters.C04_StatesAndPrimitives;
using GameHosting;
using OpenTK.Graphics.OpenGL;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.6 the 0xFAFA stipple: the bits read low first, each repeated by the factor, and read back the way the book queries them.</summary>
[TestOf(typeof(StipplePattern))]
public sealed class StipplePatternTests
{
    [Test]
    public void FaFaStippleIsTwoOffTwoOnTwoOffTenOn()
    {
        var image = TestRender.Frame("stipple-pattern", 0);
        var on = Enumerable.Range(20, 360).Select(x => Drawn.At(image, x, 150)).ToList();
        // Find the start of a 10-px run and check the following 32-px period.
        int start = Enumerable.Range(2, 64).First(i => !on[i - 1] && Enumerable.Range(i, 10).All(j => on[j]) && !on[i + 10]);
        var expected = new List<bool>();
        // 16 bits x factor 2 = 32 px, which hold the 16-px motif twice because the pattern is FA twice.
        foreach (var (length, value) in new[] { (10, true), (2, false), (2, true), (2, false), (10, true), (2, false), (2, true), (2, false), (10, true) })
            expected.AddRange(Enumerable.Repeat(value, length));
        Assert.That(on.Skip(start).Take(expected.Count), Is.EqualTo(expected));
    }

    [Test]
    public void StippleIsReadBackAsTheBookQueriesIt()
    {
        using var context = new OffscreenContext(64, 64);
        GL.LineStipple(2, Convert.ToInt16("FAFA", 16));
        var (factor, pattern) = StipplePattern.QueryStipple();
        Assert.That(factor, Is.EqualTo(2));
        Assert.That((ushort)pattern, Is.EqualTo(0xFAFA));
    }
}
