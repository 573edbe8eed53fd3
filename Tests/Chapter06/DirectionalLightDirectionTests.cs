using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5.1 Light direction: the light from below leaves the floor its ambient.</summary>
[TestOf(typeof(DirectionalLightDirection))]
public sealed class DirectionalLightDirectionTests
{
    [Test]
    public void DirectionalLightFromBelow() =>
        CheckProbes("directional-light-direction", 0, TestScene(OracleCamera.Orbit(0), 0, [D1Light with { Position = (new V3(0, -0.5, 0.5), 0) }]),
            Probe.Floor(-3, -4), Probe.Object("cube", -1, 0.5, -0.5), Probe.Object("sphere", 2.5, 0.6, -1.4));
}
