using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.5 points: two vertices in one Begin/End block draw two points.</summary>
[TestOf(typeof(TwoPoints))]
public sealed class TwoPointsTests
{
    [Test]
    public void TwoPointsShowTwoWhitePixels()
    {
        var image = TestRender.Frame("points-two", 0);
        var (cx, cy) = TestRender.NdcToPixel(0, 0);
        var (tx, ty) = TestRender.NdcToPixel(0, 0.5f);
        Assert.That(Pixels.AnyNear(image, cx, cy, 1, Pixels.White), Is.True, "the point at the centre");
        Assert.That(Pixels.AnyNear(image, tx, ty, 1, Pixels.White), Is.True, "the point at (0, 0.5)");
        Assert.That(Drawn.Count(image), Is.EqualTo(2), "two one-pixel points and nothing else");
    }
}
