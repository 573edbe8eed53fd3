using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.5 points: "a tiny white pixel in the middle of your screen".</summary>
[TestOf(typeof(SinglePoint))]
public sealed class SinglePointTests
{
    [Test]
    public void OnePointIsOneWhitePixelInTheMiddle()
    {
        var image = TestRender.Frame("point", 0);
        Assert.That(Drawn.Count(image), Is.EqualTo(1));
        Assert.That(Pixels.AnyNear(image, 200, 150, 1, Pixels.White), Is.True);
    }
}
