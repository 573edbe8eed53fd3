using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.6 lines: the line from (-2,-1) to (2,1) is clipped to the screen and crosses its centre.</summary>
[TestOf(typeof(SingleLine))]
public sealed class SingleLineTests
{
    [Test]
    public void TheLineCrossesTheCentreDiagonally()
    {
        var image = TestRender.Frame("line", 0);
        // y = x / 2: rows 225 at col 0, 150 at col 200, 75 at col 400.
        foreach (var (x, y) in new[] { (2, 224), (100, 187), (200, 150), (300, 112), (397, 76) })
            Assert.That(Pixels.AnyNear(image, x, y, 1, Pixels.White), Is.True, $"line near ({x},{y})");
        Pixels.AssertColor(image, 200, 100, Pixels.CadetBlue);
    }
}
