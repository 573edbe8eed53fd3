using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5 the orbiting test scene (GameFramework's <see cref="GameFramework.LightingScene"/>, not a chapter scene class, so no [TestOf]).</summary>
public sealed class LightingSceneTests
{
    static readonly (int, int, int) Red = (255, 0, 0), Blue = (0, 0, 255);

    [Test]
    public void OrbitCameraStartsLookingFromMinusZ()
    {
        var image = TestRender.Frame("lighting-scene", 0);
        var camera = OracleCamera.Orbit(0);
        var (sx, sy) = Pixel(camera, new V3(2.5, 1, -0.5));
        Assert.That(sx, Is.LessThan(200), "at angle 0, +X is on the screen's left");
        Pixels.AssertColor(image, sx, sy, Red, 0, "sphere");
        var (cx, cy) = Pixel(camera, new V3(-1, 0.5, -0.5));
        Pixels.AssertColor(image, cx, cy, Blue, 0, "cube");
    }
}
