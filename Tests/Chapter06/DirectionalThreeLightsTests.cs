using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5.1 On your own: the green Light2 from the screen's right.</summary>
[TestOf(typeof(DirectionalThreeLights))]
public sealed class DirectionalThreeLightsTests
{
    [Test]
    public void DirectionalThreeLights() =>
        CheckProbes("directional-three-lights", 0, TestScene(OracleCamera.Orbit(0), 0, [D1Light, D3Red, D4Green]),
            Probe.Floor(-3, -4), Probe.Object("cube", -1, 0.5, -0.5), Probe.Object("sphere", 2.0, 1.0, -1.3), Probe.Object("sphere", 3.0, 1.0, -1.3));

    /// <summary>Frame 400 (200° round the orbit, as in the book's picture): the cube's +X face looks toward the
    /// screen's right, where the green light comes from, and is plainly green.</summary>
    [Test]
    public void DirectionalThreeLightsGreenFace()
    {
        const int frame = 400;
        var oracle = TestScene(OracleCamera.Orbit(frame), 0, [D1Light, D3Red, D4Green]);
        var face = Probe.Object("cube", 0, 0.8, 0.9);
        CheckProbes("directional-three-lights", frame, oracle,
            face, Probe.Object("cube", -1, 0.8, 1.5), Probe.Object("sphere", 3.2, 1.2, 0.2), Probe.Floor(-4, 4));
        var (x, y, _) = FindPixel(oracle, face);
        var (r, g, b, _) = Render("directional-three-lights", frame)[x, y];
        Assert.That(g, Is.GreaterThan(200), $"the cube's side toward the green light is green: ({r},{g},{b})");
        Assert.That(g, Is.GreaterThan(Math.Max(r, b) + 100), $"and mostly green: ({r},{g},{b})");
    }
}
