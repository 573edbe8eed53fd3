using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.7 polygon smoothing by the accumulation buffer: the anti-aliased edges come from the jittered pictures.</summary>
[TestOf(typeof(PolygonSmoothAccum))]
public sealed class PolygonSmoothAccumTests
{
    /// <summary>Averaged over eight jittered pictures the right triangle's edge pixels are partly covered; the left
    /// one, drawn once, has none (every pixel is white or the sky).</summary>
    [Test]
    public void AccumulatedTriangleHasSoftEdgesTheSingleOneHasNone()
    {
        var image = TestRender.Frame("polygon-smooth-accum", 0);
        Drawn.AssertSoftEdgesOnlyOnTheRight(image, 300, "the triangle drawn once", "partly covered edge pixels of the accumulated triangle");
    }
}
