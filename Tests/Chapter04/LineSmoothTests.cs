using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>
/// 1.4.5-1.4.6 anti-aliasing: the same lines and 12-px points on the left without smoothing, on the right with
/// LineSmooth and PointSmooth and blending. Smoothing makes the points round; blending turns the coverage into edge
/// pixels between white and the sky, which the left half has none of.
/// </summary>
[TestOf(typeof(LineSmooth))]
public sealed class LineSmoothTests
{
    /// <summary>Points at x = centre - 0.25, centre, centre + 0.25 on y = -0.4; a 12-px point's corner pixel is 7.8 px
    /// from its centre, outside the round point's radius of 6.</summary>
    [Test]
    public void SmoothedPointsAreRoundTheOthersSquare()
    {
        var image = TestRender.Frame("line-smooth", 0);
        Assert.Multiple(() =>
        {
            foreach (float x in new[] { -0.25f, 0f, 0.25f })
            {
                var (lx, ly) = TestRender.NdcToPixel(-0.5f + x, -0.4f);
                var (rx, ry) = TestRender.NdcToPixel(0.5f + x, -0.4f);
                Pixels.AssertColor(image, lx, ly, Pixels.White, message: "left point's centre");
                Pixels.AssertColor(image, lx - 6, ly - 6, Pixels.White, message: "left point's corner: square");
                Pixels.AssertColor(image, lx + 5, ly + 5, Pixels.White, message: "left point's corner: square");
                Pixels.AssertColor(image, rx, ry, Pixels.White, message: "right point's centre");
                Pixels.AssertColor(image, rx - 6, ry - 6, Pixels.CadetBlue, message: "right point's corner: round");
                Pixels.AssertColor(image, rx + 5, ry + 5, Pixels.CadetBlue, message: "right point's corner: round");
            }
        });
    }

    [Test]
    public void OnlyTheRightHalfHasPartlyCoveredEdgePixels()
    {
        var image = TestRender.Frame("line-smooth", 0);
        Drawn.AssertSoftEdgesOnlyOnTheRight(image, 500, "unsmoothed: every pixel white or the sky", "smoothed and blended: partly covered edge pixels (about 1050 at 400x300)");
    }
}
