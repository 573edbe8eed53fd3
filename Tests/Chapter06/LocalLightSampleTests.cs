using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5.2 Local lights: the light moves with the sphere, its marker where the light is.</summary>
[TestOf(typeof(LocalLightSample))]
public sealed class LocalLightSampleTests
{
    static readonly (int, int, int) Blue = (0, 0, 255);

    [TestCase(0)]
    [TestCase(20)]
    [TestCase(120)]
    public void LocalLightMarkerIsWhereTheLightIs(int frame)
    {
        var image = TestRender.Frame("local-light-orbit", frame);
        // The light: sphere centre + Ry(lightAngle) · (-2, 0, -2), lightAngle = 90°/s.
        double a = frame * 90.0 / 60 * Math.PI / 180;
        var light = new V3(2.5 + -2 * Math.Cos(a) + -2 * Math.Sin(a), 1, -0.5 + 2 * Math.Sin(a) - 2 * Math.Cos(a));
        var (x, y) = Pixel(OracleCamera.Orbit(frame), light);
        Pixels.AssertColor(image, x, y, Blue, 0, $"marker at {light}");
    }
}
