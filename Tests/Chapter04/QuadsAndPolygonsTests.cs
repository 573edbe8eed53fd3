using GameApplication.Chapters.C04_StatesAndPrimitives;
using GameFramework.Imaging;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>
/// 1.4.9 quadrilaterals and polygons, probed where the scene's vertices put each primitive: filled around x = -0.5,
/// outlined around x = 0.5 (0.3 either side for the quads, 0.35 for the hexagon).
/// </summary>
[TestOf(typeof(QuadsAndPolygons))]
public sealed class QuadsAndPolygonsTests
{
    /// <summary>Asserts each probe (NDC x, y): white within a pixel when <c>drawn</c>, else the sky.</summary>
    static void AssertProbes(RgbaImage image, params (float X, float Y, bool Drawn, string What)[] probes) =>
        Assert.Multiple(() =>
        {
            foreach (var (nx, ny, drawn, what) in probes)
            {
                var (x, y) = TestRender.NdcToPixel(nx, ny);
                if (drawn) Assert.That(Pixels.AnyNear(image, x, y, 1, Pixels.White), Is.True, $"{what}: white within 1 px of ({x},{y})");
                else Pixels.AssertColor(image, x, y, Pixels.CadetBlue, 0, what);
            }
        });

    /// <summary>Every four vertices make one quad: two quads, y -0.7..-0.1 and 0.1..0.7, with the sky between them
    /// (a strip or one polygon of the same vertices would cover it).</summary>
    [Test]
    public void QuadsTakeFourVerticesEach()
    {
        AssertProbes(TestRender.Frame("quads", 0),
            (-0.5f, -0.4f, true, "lower filled quad"),
            (-0.5f, 0.4f, true, "upper filled quad"),
            (-0.5f, 0f, false, "between the filled quads"),
            (-0.85f, 0.4f, false, "left of the filled quads"),
            (0.5f, -0.4f, false, "inside the lower outline"),
            (0.5f, 0.4f, false, "inside the upper outline"),
            (0.5f, 0f, false, "between the outlines"),
            (0.5f, -0.1f, true, "lower outline's top edge"),
            (0.5f, 0.1f, true, "upper outline's bottom edge"),
            (0.2f, 0.4f, true, "upper outline's left edge"),
            (0.8f, -0.4f, true, "lower outline's right edge"));
    }

    /// <summary>After the first four vertices each left/right pair adds a quad: rows of pairs at y = -0.7, -0.25, 0.2
    /// and 0.65 make three quads without gaps, and outlined, the inner pairs' edges show.</summary>
    [Test]
    public void QuadStripAddsAQuadPerPair()
    {
        AssertProbes(TestRender.Frame("quad-strip", 0),
            (-0.5f, -0.5f, true, "first filled quad"),
            (-0.5f, 0f, true, "second filled quad, from the second and third pairs"),
            (-0.5f, 0.45f, true, "third filled quad"),
            (-0.5f, 0.8f, false, "above the last pair"),
            (0.54f, -0.25f, true, "outline: the second pair's edge"),
            (0.5f, 0.2f, true, "outline: the third pair's edge"),
            (0.5f, -0.5f, false, "inside the first outlined quad"),
            (0.5f, 0f, false, "inside the second outlined quad"),
            (0.5f, 0.45f, false, "inside the third outlined quad"));
    }

    /// <summary>One polygon of six vertices: filled it covers the hexagon out to its corner at x = cx + 0.35; outlined it
    /// has only its rim, closed from the last vertex back to the first, and no diagonal inside (triangles or a fan
    /// of the same vertices would draw some).</summary>
    [Test]
    public void PolygonIsOneClosedHexagon()
    {
        const float r = 0.35f, h = 0.4330127f; // 0.5 * sin 60°
        AssertProbes(TestRender.Frame("polygon", 0),
            (-0.5f, 0f, true, "filled hexagon's centre"),
            (-0.5f + 0.3f, 0f, true, "filled hexagon near its right corner"),
            (-0.5f - 0.3f, 0f, true, "filled hexagon near its left corner"),
            (-0.5f + 0.3f, 0.4f, false, "outside the filled hexagon's upper right edge"),
            (0.5f, h, true, "outline's top edge"),
            (0.5f, -h, true, "outline's bottom edge"),
            (0.5f + 0.75f * r, -h / 2, true, "outline's closing edge, last vertex to first"),
            (0.5f, 0f, false, "outline's centre"),
            (0.5f + r / 4, h / 2, false, "no diagonal from the first vertex to the third"),
            (0.5f, 0.2f, false, "no diagonal through the centre"));
    }
}
