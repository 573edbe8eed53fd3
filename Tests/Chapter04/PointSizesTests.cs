using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.5 point sizes: PointSize 0.5 .. 7.5 along y = 0, at the probes' 400x300 and the book's 800x600 (a
/// point's size is in pixels, so the squares are the same at both).</summary>
[TestOf(typeof(PointSizes))]
public sealed class PointSizesTests
{
    /// <summary>What point-sizes' Teaches says: sizes 0.5..7.5 draw squares of 1, 1, 2, 3, 4, 5, 6 and 7 pixels.</summary>
    [Test]
    public void PointSizesDrawTheWidthsTheSceneNames()
    {
        var image = TestRender.Frame("point-sizes", 0, TestRender.GoldenWidth, TestRender.GoldenHeight);
        var widths = new List<int>();
        for (int x = 0; x < image.Width; x++)
        {
            int tallest = 0; // a point's width is its height: the longest white column run near the row y = 0
            for (int y = 280; y < 320; y++)
                if (image[x, y].R == 255) tallest++;
            if (tallest == 0) continue;
            if (x == 0 || Enumerable.Range(280, 40).All(y => image[x - 1, y].R != 255)) widths.Add(0);
            widths[^1]++;
        }
        Assert.That(widths, Is.EqualTo(new[] { 1, 1, 2, 3, 4, 5, 6, 7 }));
    }

    [Test]
    public void PointSizesGrowAlongTheMiddle()
    {
        var image = TestRender.Frame("point-sizes", 0);
        // Points at x = -0.75 .. 0.75 (cols 50, 100, ... 350): sizes 2..8 px after rounding (±1).
        for (int i = 1; i < 8; i++)
        {
            int col = (int)((-1.0f + 0.25f * i + 1) * 200);
            int width = 0;
            for (int x = col - 8; x <= col + 8; x++) if (Drawn.At(image, x, 150) || Drawn.At(image, x, 149)) width++;
            Assert.That(width, Is.InRange(i, i + 2), $"point {i} at col {col}, requested size {0.5 + i}");
        }
        Assert.That(Pixels.AnyNear(image, 380, 150, 10, Pixels.White), Is.False, "nothing right of the last point");
    }
}
