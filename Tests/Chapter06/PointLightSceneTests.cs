using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5.2 Point light: set after the view, so given in world space; the attenuations.</summary>
[TestOf(typeof(PointLightScene))]
public sealed class PointLightSceneTests
{
    [TestCase(0)]
    [TestCase(180)]
    public void PointLight(int frame)
    {
        var camera = OracleCamera.Orbit(frame);
        var oracle = TestScene(camera, 4, [YellowPoint(camera, new V3(0.5, 1, 0.5))]);
        CheckProbes("point-light", frame, oracle,
            Probe.Floor(0.6, -0.4), Probe.Floor(0.9, -0.9), Probe.Floor(-1.7, -1.2), Probe.Floor(-3, 2.5), Probe.Floor(-4, -4));
    }

    /// <summary>Three quarters of an orbit on, the camera looks from +X at the cube's +X face, which the light
    /// half a unit in front of it lights dimly (N·L from about 0.3 to 0.7).</summary>
    [Test]
    public void PointLightOnTheCubesFace()
    {
        const int frame = 540;
        var camera = OracleCamera.Orbit(frame);
        var oracle = TestScene(camera, 4, [YellowPoint(camera, new V3(0.5, 1, 0.5))]);
        CheckProbes("point-light", frame, oracle,
            Probe.Object("cube", 0, 1.0, 0.5), Probe.Object("cube", 0, 0.2, 1.2), Probe.Object("cube", 0, 1.3, 1.3), Probe.Floor(1.2, 0.8));
    }

    [TestCase("point-attenuation-neutral", 0.25, 0.25, 0.0)]
    [TestCase("point-attenuation-dim", 0.25, 0.25, 0.25)]
    [TestCase("point-attenuation-huge", 0.01, 0.1, 0.0)]
    public void PointLightAttenuation(string id, double kc, double kl, double kq)
    {
        var camera = OracleCamera.Orbit(0);
        var oracle = TestScene(camera, 4, [YellowPoint(camera, new V3(0.5, 1, 0.5), kc, kl, kq)]);
        CheckProbes(id, 0, oracle, Probe.Floor(0.6, -0.4), Probe.Floor(-1.7, -1.2), Probe.Floor(5.5, -2), Probe.Floor(-4, -4));
    }
}
