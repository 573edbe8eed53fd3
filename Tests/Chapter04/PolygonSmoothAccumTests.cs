using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.7 polygon smoothing by the accumulation buffer: the anti-aliased edges come from the jittered pictures.</summary>
[TestOf(typeof(PolygonSmoothAccum))]
public sealed class PolygonSmoothAccumTests
{
    static readonly int Bg = Pixels.CadetBlue.R;

    /// <summary>Averaged over eight jittered pictures the right triangle's edge pixels are partly covered; the left
    /// one, drawn once, has none (every pixel is white or the sky).</summary>
    [Test]
    public void AccumulatedTriangleHasSoftEdgesTheSingleOneHasNone()
    {
        var image = TestRender.Frame("polygon-smooth-accum", 0);
        int left = 0, right = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
            {
                var (r, _, _, _) = image[x, y];
                if (r <= Bg + 16 || r >= 255 - 16) continue;
                if (x < image.Width / 2) left++; else right++;
            }
        Assert.That(left, Is.Zero, "the triangle drawn once");
        Assert.That(right, Is.GreaterThan(300), "partly covered edge pixels of the accumulated triangle");
    }
}
