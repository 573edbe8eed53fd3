using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.2.1 On Your Own: the smooth triangle and its flat exercise.</summary>
[TestOf(typeof(ShadingTriangle))]
public sealed class ShadingTriangleTests
{
    static readonly (int, int, int) Red = (255, 0, 0), Green = (0, 255, 0), Blue = (0, 0, 255);

    [Test]
    public void ShadingTriangleCornersAndFlatMode()
    {
        var camera = new OracleCamera(new V3(0, 0, 30), new V3(0, 0, 0), new V3(0, 1, 0), 60, 400, 300);
        var smooth = TestRender.Frame("shading-triangle", 0);
        var flat = TestRender.Frame("shading-triangle-flat", 0);
        // Just inside each corner the smooth triangle is almost that corner's colour.
        (V3 At, (int, int, int) Colour)[] corners = [(new V3(-9, -9, -5), Red), (new V3(18, -9.5, -5), Green), (new V3(-9.5, 18, -5), Blue)];
        foreach (var (at, colour) in corners)
        {
            var (x, y) = Pixel(camera, at);
            Pixels.AssertColor(smooth, x, y, colour, 40, $"smooth corner near {at}");
            Pixels.AssertColor(flat, x, y, Blue, 0, $"flat triangle near {at}");
        }
        // Below the middle: the edge-on grid and the Y axis cross the middle itself.
        var (mx, my) = Pixel(camera, new V3(0, -2, -5));
        var (r, g, b, _) = smooth[mx, my];
        Assert.That(new[] { r, g, b }, Is.All.InRange(40, 200), "colours blend in the middle");
        Pixels.AssertColor(flat, mx, my, Blue, 0, "flat: the last vertex's colour everywhere");
    }

    /// <summary>
    /// The grid is edge-on through the middle of the picture and the triangle lies behind it (z = -5): the
    /// grid lines nearer the camera and the green Y axis (at z = 0) must show over the triangle, as in the
    /// book's screenshot — which takes the depth test.
    /// </summary>
    [TestCase("shading-triangle")]
    [TestCase("shading-triangle-flat")]
    public void ShadingTriangleIsBehindTheGridAndTheYAxis(string id)
    {
        var image = TestRender.Frame(id, 0);
        var camera = new OracleCamera(new V3(0, 0, 30), new V3(0, 0, 0), new V3(0, 1, 0), 60, 400, 300);
        var (ax, ay) = Pixel(camera, new V3(0, 0.6, 0));
        bool green = false;
        for (int dx = -1; dx <= 1; ++dx) green |= image[ax + dx, ay] is { R: 0, G: 255, B: 0 };
        Assert.That(green, Is.True, $"the green Y axis over the triangle near ({ax},{ay})");
        // Inside the triangle (x from -9 to 9 at y = 0), the row of the edge-on grid is grey (red where the X axis,
        // from x = 0 to 1, lies on it).
        var (left, row) = Pixel(camera, new V3(-9, 0, -5));
        var (right, _) = Pixel(camera, new V3(9, 0, -5));
        int grey = 0, columns = 0;
        for (int x = left; x <= right; x += 4, ++columns)
        {
            bool any = false;
            for (int y = row - 1; y <= row + 1; ++y) any |= image[x, y] is { R: 128, G: 128, B: 128 } or { R: 255, G: 0, B: 0 };
            if (any) ++grey;
        }
        Assert.That(grey, Is.EqualTo(columns), "the nearer grid lines stay in front of the triangle");
    }
}
