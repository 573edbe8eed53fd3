using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.7 polygon modes: the five squares' modes accumulate per face, counter-clockwise (front) and clockwise (back).</summary>
[TestOf(typeof(PolygonModes))]
public sealed class PolygonModesTests
{
    // Squares of side 0.3 at x = -0.8, -0.4, 0, 0.4, 0.8: centre cols 40, 120, 200, 280, 360, rows 128..172.
    [TestCase("polygon-modes", new[] { false, false, true, true, false })]
    [TestCase("polygon-modes-back", new[] { true, false, true, false, false })]
    public void PolygonModesAccumulatePerFace(string sceneId, bool[] filled)
    {
        var image = TestRender.Frame(sceneId, 0);
        for (int i = 0; i < 5; i++)
        {
            int col = 40 + 80 * i;
            Assert.That(Drawn.At(image, col, 150), Is.EqualTo(filled[i]), $"square {i + 1} interior filled");
        }
        // Outlined squares show their left edge (col 10 for square 1); Back Point shows only corners.
        if (!filled[0]) Assert.That(Pixels.AnyNear(image, 10, 150, 1, Pixels.White), Is.True, "square 1 outline");
        Assert.That(Pixels.AnyNear(image, 90, 150, 1, Pixels.White), Is.EqualTo(sceneId == "polygon-modes"), "square 2 edge line");
        if (sceneId == "polygon-modes-back")
            Assert.That(Pixels.AnyNear(image, 90, 128, 1, Pixels.White), Is.True, "square 2 corner point");
    }

    /// <summary>The Point-mode square of polygon-modes-back shows its four corners as points of PointSize 6.</summary>
    [Test]
    public void BackPointModeCornersAreLargePoints()
    {
        var image = TestRender.Frame("polygon-modes-back", 0, TestRender.GoldenWidth, TestRender.GoldenHeight);
        foreach (var (cx, cy) in new[] { (-0.55f, -0.15f), (-0.25f, -0.15f), (-0.55f, 0.15f), (-0.25f, 0.15f) })
        {
            var (px, py) = TestRender.NdcToPixel(cx, cy, TestRender.GoldenWidth, TestRender.GoldenHeight);
            int lit = 0;
            for (int dy = -5; dy <= 5; dy++)
                for (int dx = -5; dx <= 5; dx++)
                    if (image[px + dx, py + dy].R == 255) lit++;
            Assert.That(lit, Is.InRange(25, 49), $"corner ({cx}, {cy}) near pixel ({px}, {py}): {lit} white pixels, a 6-px point has 36");
        }
    }
}
