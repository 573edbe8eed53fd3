using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5 the test scene from (0, 5, 10), unlit.</summary>
[TestOf(typeof(StaticLightingScene))]
public sealed class StaticLightingSceneTests
{
    static readonly (int, int, int) Grey = (102, 102, 102), Red = (255, 0, 0), Green = (0, 255, 0), Blue = (0, 0, 255);

    [Test]
    public void StaticTestSceneShowsFlatUnlitColoursWhereTheObjectsProject()
    {
        var image = TestRender.Frame("lighting-scene-static", 0);
        var camera = new OracleCamera(new V3(0, 5, 10), new V3(0, 0, 0), new V3(0, 1, 0), 60, 400, 300);
        // The torus is a ring: probe its tube at the top, not its hole.
        var (tx, ty) = Pixel(camera, new V3(0, 2.5 + 0.8, -2));
        Pixels.AssertColor(image, tx, ty, Green, 0, "torus tube (top)");
        var (hx, hy) = Pixel(camera, new V3(0, 2.5, -2));
        Assert.That(image[hx, hy].G, Is.Not.EqualTo(255), "the torus hole shows what is behind it");
        var (sx, sy) = Pixel(camera, new V3(2.5, 1, -0.5));
        Pixels.AssertColor(image, sx, sy, Red, 0, "sphere centre");
        var (cx, cy) = Pixel(camera, new V3(-1, 0.5, 1.5));
        Pixels.AssertColor(image, cx, cy, Blue, 0, "cube front face");
        // Floor between grid lines (cells are 0.5 wide; lines at multiples of 0.5).
        var (fx, fy) = Pixel(camera, new V3(3.25, -0.01, 4.25));
        Pixels.AssertColor(image, fx, fy, Grey, 0, "floor");
    }
}
