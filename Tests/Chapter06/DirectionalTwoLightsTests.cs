using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5.1 Two lights: blue from above, red from below.</summary>
[TestOf(typeof(DirectionalTwoLights))]
public sealed class DirectionalTwoLightsTests
{
    [Test]
    public void DirectionalTwoLights() =>
        CheckProbes("directional-two-lights", 0, TestScene(OracleCamera.Orbit(0), 0, [D1Light, D3Red]),
            Probe.Floor(-3, -4), Probe.Object("cube", -1, 0.5, -0.5), Probe.Object("sphere", 2.5, 1.0, -1.5));
}
