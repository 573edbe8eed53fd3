using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>Independent checks of the 1.4.9 Sample at the book's 800x600, from the NDC maths of its vertices. That it
/// resets the polygon mode is <see cref="StatesAndPrimitivesGLStateTests"/>' check of every 1.4 scene.</summary>
[TestOf(typeof(Sample))]
public sealed class SampleTests
{
    const int W = 800, H = 600;
    static GameFramework.Imaging.RgbaImage image = null!;

    [OneTimeSetUp]
    public void RenderOnce() => image = TestRender.Frame("primitives-sample", 0, W, H);

    public static IEnumerable<TestCaseData> PointCentres()
    {
        const float scale = 0.125f;
        for (int x = 0; x < 4; x++)
            for (int y = 0; y < 4; y++)
                yield return new TestCaseData(-0.9f + x * scale, 0.9f - y * scale);
    }

    [TestCaseSource(nameof(PointCentres))]
    public void EachOfTheSixteenPointsIsWhite(float ndcX, float ndcY)
    {
        var (px, py) = TestRender.NdcToPixel(ndcX, ndcY, W, H);
        // A 4-px point covers the 4x4 block around its centre; check the pixel just inside it.
        Pixels.AssertColor(image, px, py, Pixels.White, message: $"point at NDC ({ndcX}, {ndcY})");
        Pixels.AssertColor(image, px - 1, py - 1, Pixels.White, message: $"point at NDC ({ndcX}, {ndcY})");
    }

    // Probe table for the book's vertices (pixel, expected), ±1 px.
    [TestCase(65, 30, false, TestName = "between points")]
    [TestCase(310, 40, true, TestName = "inside a back-facing triangle")]
    [TestCase(340, 60, false, TestName = "lower-right half of a triangle cell")]
    [TestCase(560, 100, true, TestName = "quad grid left line")]
    [TestCase(585, 48, false, TestName = "inside a quad outline")]
    [TestCase(610, 100, true, TestName = "quad grid inner line")]
    [TestCase(485, 318, true, TestName = "strip diagonal")]
    [TestCase(500, 320, false, TestName = "inside a strip cell off the diagonal")]
    [TestCase(340, 375, true, TestName = "fan right edge")]
    [TestCase(320, 330, false, TestName = "inside the fan between spokes")]
    [TestCase(400, 250, false, TestName = "empty middle band")]
    [TestCase(400, 550, false, TestName = "empty bottom")]
    public void SpecProbe(int x, int y, bool white)
    {
        if (white)
            Assert.That(Pixels.AnyNear(image, x, y, 1, Pixels.White), Is.True, $"white within 1 px of ({x},{y})");
        else
            Pixels.AssertColor(image, x, y, Pixels.CadetBlue);
    }

    [Test]
    public void BackgroundIsCadetBlue() => Pixels.AssertColor(image, 5, 595, Pixels.CadetBlue);
}
