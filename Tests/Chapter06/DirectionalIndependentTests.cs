using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5.1 Independently lit objects and its broken step.</summary>
[TestOf(typeof(DirectionalIndependent))]
public sealed class DirectionalIndependentTests
{
    [Test]
    public void IndependentlyLitObjects()
    {
        var image = TestRender.Frame("directional-independent", 0);
        var camera = OracleCamera.Orbit(0);
        var (fx, fy) = Pixel(camera, new V3(-4.25, -0.01, -3.25));
        Pixels.AssertColor(image, fx, fy, (61, 10, 255), 2, "floor: blue and purple");
        // The green light comes from world -X (a quarter round its circle): the sphere's side toward the screen's right.
        var (sx, sy) = Pixel(camera, new V3(1.6, 1.2, -0.8));
        var sphere = image[sx, sy];
        Assert.That((sphere.R, sphere.B), Is.EqualTo((10, 10)), "the sphere is lit by the green light only (plus the 0.04 global ambient)");
        Assert.That(sphere.G, Is.GreaterThan(100));
        var (tx, ty) = Pixel(camera, new V3(0, 2.5 + 0.8, -2.2));
        var torus = image[tx, ty];
        Assert.That((torus.G, torus.B), Is.EqualTo((10, 10)), "the torus is lit by the red light only (plus the 0.04 global ambient)");
        Assert.That(torus.R, Is.GreaterThan(100));

        var broken = TestRender.Frame("directional-independent-broken", 0)[tx, ty];
        Assert.That(broken.B, Is.GreaterThan(100), "without the reset the torus gets Light1's purple");
    }

    /// <summary>The lights start where the book's screenshot shows them (red 45° up, green a quarter round: 15°/s and
    /// 30°/s), so the first frame's debug lines are readable, and six seconds on they have moved on.</summary>
    [TestCase("directional-independent", 0, 45, 90)]
    [TestCase("directional-independent-broken", 0, 45, 90)]
    [TestCase("directional-independent", 360, 135, 270)]
    public void DebugLinesShowBothLightDirections(string id, int frame, double redAngleY, double greenAngleX) =>
        DebugLines.AssertReadable(TestRender.Frame(id, frame), redAngleY, greenAngleX);
}
