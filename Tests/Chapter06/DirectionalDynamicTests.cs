using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5.1 Dynamic lights: world-space lights set after the view, and their debug lines.</summary>
[TestOf(typeof(DirectionalDynamic))]
public sealed class DirectionalDynamicTests
{
    static readonly (int, int, int) Red = (255, 0, 0), Green = (0, 255, 0);

    /// <summary>Frame 180 of the dynamic lights: the green light has gone a quarter round (its line points along
    /// +X), the red one 45° up; both debug lines are long enough to read.</summary>
    [Test]
    public void DynamicLightsDebugLinesShowTheDirections()
    {
        var image = TestRender.Frame("directional-dynamic", 180);
        var camera = OracleCamera.Orbit(0);
        var origin = new V3(4, 4, 0);
        (V3 End, (int, int, int) Colour, string What)[] lines =
        [
            (origin + new V3(1, 0, 0), Green, "green: the light at (-1,0,0) shines along +X"),
            (origin + new V3(0, Math.Sqrt(0.5), Math.Sqrt(0.5)), Red, "red: 45° up its vertical circle"),
        ];
        foreach (var (end, colour, what) in lines)
        {
            var (x0, y0) = camera.ToPixel(origin);
            var (x1, y1) = camera.ToPixel(end);
            Assert.That(Math.Sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0)), Is.GreaterThan(12), $"{what}: long on screen");
            var mid = origin * 0.5 + end * 0.5;
            var (mx, my) = Pixel(camera, mid);
            bool found = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    found |= image[mx + dx, my + dy] is var p && (p.R, p.G, p.B) == colour;
            Assert.That(found, Is.True, $"{what}: the line's middle near ({mx},{my})");
        }
    }

    [TestCase(0, 61)]
    [TestCase(1080, 255)]
    public void DynamicLightsFloorFollowsTheRedLight(int frame, int red)
    {
        // redAngleY = 15°/s: at 18 s (270°) the red light shines straight down, adding 0.8 red to the floor.
        var image = TestRender.Frame("directional-dynamic", frame);
        var camera = OracleCamera.Orbit(0);
        var (x, y) = Pixel(camera, new V3(-4.25, -0.01, -3.25));
        Pixels.AssertColor(image, x, y, (red, 61, 253), 2, "floor");
        // The debug lines start at world (4, 4, 0): the upper left of the image.
        var (lx, ly) = Pixel(camera, new V3(4, 4, 0));
        Assert.That(lx, Is.LessThan(100));
        Assert.That(ly, Is.LessThan(60));
    }
}
