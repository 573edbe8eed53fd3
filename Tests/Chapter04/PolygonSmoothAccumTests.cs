using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>
/// 1.4.7 with the accumulation buffer: only the right triangle, averaged over eight sub-pixel shifts, has edge
/// pixels between the background and white; the left one, drawn once, is hard-edged.
/// </summary>
[TestOf(typeof(PolygonSmoothAccum))]
public class PolygonSmoothAccumTests
{
    [Test]
    public void OnlyTheAccumulatedTriangleHasSoftEdges()
    {
        var image = TestRender.Frame("polygon-smooth-accum", 0);
        var background = (image.Pixels[0], image.Pixels[1], image.Pixels[2]);
        int left = 0, right = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
            {
                int i = (y * image.Width + x) * 4;
                var p = (image.Pixels[i], image.Pixels[i + 1], image.Pixels[i + 2]);
                if (p == background || p == ((byte)255, (byte)255, (byte)255)) continue;
                if (x < image.Width / 2) left++; else right++;
            }
        Assert.Multiple(() =>
        {
            Assert.That(left, Is.Zero, "the triangle drawn once has only background and white pixels");
            Assert.That(right, Is.GreaterThan(100), "the accumulated triangle's edge pixels lie between background and white");
        });
    }
}
