using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5.1 Dynamic lights: world-space lights set after the view, and their debug lines.</summary>
[TestOf(typeof(DirectionalDynamic))]
public sealed class DirectionalDynamicTests
{
    /// <summary>Frame 180 of the dynamic lights (3 s): the green light has gone a quarter round (its line points along
    /// +X), the red one 45° up; both debug lines are long enough to read.</summary>
    [Test]
    public void DynamicLightsDebugLinesShowTheDirections() =>
        DebugLines.AssertReadable(TestRender.Frame("directional-dynamic", 180), redAngleY: 45, greenAngleX: 90);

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
