using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5.2 Finding good attenuation: the held keys change the factors the light is drawn with.</summary>
[TestOf(typeof(AttenuationTuner))]
public sealed class AttenuationTunerTests
{
    /// <summary>The tuner's point light at (0.5, 1, 0.5) over its floor subdivided 7 times, with its finer torus and sphere.</summary>
    static GouraudOracle Tuner(int frame, double kc, double kl, double kq)
    {
        var camera = OracleCamera.Orbit(frame);
        OracleLight[] light = [YellowPoint(camera, new V3(0.5, 1, 0.5), kc, kl, kq)];
        return new GouraudOracle(camera, new LightModel(),
            OracleMesh.Plane("floor", 10, -0.01f, 7, OracleMaterial.Default, light),
            OracleMesh.From("torus", Primitives.TorusTriangles(0.2f, 0.8f, 24, 48), new V3(0, 2.5, -2), OracleMaterial.Default, light),
            OracleMesh.From("sphere", Primitives.SphereTriangles(4), new V3(2.5, 1, -0.5), OracleMaterial.Default, light),
            OracleMesh.From("cube", Primitives.CubeTriangles(), new V3(-1, 0.5, 0.5), OracleMaterial.Default, light));
    }

    static readonly Probe[] FloorProbes = [Probe.Floor(0.6, -0.4), Probe.Floor(-1.7, -1.2), Probe.Floor(-4, -4), Probe.Floor(-3, 2.5)];

    /// <summary>
    /// Frame 0 is the default attenuation (1, 0, 0). The catalogue's script holds E for 50 updates (constant −0.01
    /// each) and F for 20 (linear +0.01 each), so frame 60 is lit with (0.5, 0.2, 0): the probes match that
    /// prediction, and near the light it is plainly brighter than the unchanged factors would draw it.
    /// </summary>
    [Test]
    public void HeldKeysChangeTheAttenuationTheLightIsDrawnWith()
    {
        CheckProbes("point-attenuation-tuner", 0, Tuner(0, 1, 0, 0), FloorProbes);
        var tuned = Tuner(60, 0.5, 0.2, 0);
        CheckProbes("point-attenuation-tuner", 60, tuned, FloorProbes);
        var (x, y, hit) = FindPixel(tuned, FloorProbes[0]);
        var untouched = Tuner(60, 1, 0, 0).Predict(x, y)!.Colour.ToBytes();
        var rendered = Render("point-attenuation-tuner", 60)[x, y];
        TestContext.Out.WriteLine($"near the light at ({x},{y}): tuned {hit.Colour.ToBytes()}, untouched factors {untouched}, rendered {rendered}");
        Assert.That(rendered.R - untouched.R, Is.GreaterThan(Visible.Levels), "the tuned factors light the pool visibly brighter");
    }
}
