using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.9 The Lighting Model: global ambient, local viewer, two-sided lighting.</summary>
[TestOf(typeof(LightingModelDemo))]
public sealed class LightingModelDemoTests
{
    static readonly OracleLight ModelLight = new() { Position = (new V3(0, 1, 1), 0), Ambient = Black, Diffuse = White, Specular = White };

    static readonly OracleMaterial ModelMaterial = new() { Ambient = new V3(0.3, 0.5, 1), Diffuse = new V3(0.3, 0.5, 1), Specular = White, Shininess = 16 };

    /// <summary>
    /// The global ambient on spheres with a white material ambient, lit from the screen's right (eye-space
    /// (1, 0.5, 0.5)): on each sphere's shadowed side only the global ambient is left, in its own colour —
    /// 0.2 grey on the right sphere, (0, 0.2, 0.3) under water in the centre, black on the left.
    /// </summary>
    [Test]
    public void LightingModelGlobalAmbient()
    {
        var light = ModelLight with { Position = (new V3(1, 0.5, 0.5), 0) };
        var material = ModelMaterial with { Ambient = White };
        V3[] globals = [new(0.2, 0.2, 0.2), new(0, 0.2, 0.3), Black];
        var shadowed = new List<(int R, int G, int B)>();
        for (int i = 0; i < 3; ++i)
        {
            double cx = -3 + 3 * i;
            // World +X is the screen's left from this camera: the shadowed side is toward +X.
            var dark = Probe.Object($"sphere{i + 1}", cx + 0.75, 1.0, -0.55);
            var oracle = ThreeSpheres(light, new LightModel { GlobalAmbient = globals[i] }, material, material, material);
            CheckProbes("lighting-model-ambient", 0, oracle, dark, Probe.Object($"sphere{i + 1}", cx - 0.5, 1.3, -0.7));
            var (x, y, hit) = FindPixel(oracle, dark);
            var (er, eg, eb) = globals[i].ToBytes();
            var (pr, pg, pb) = hit.Colour.ToBytes();
            Assert.That(new[] { pr - er, pg - eg, pb - eb }, Is.All.InRange(-1, 1), $"sphere {i + 1}'s shadowed side is the global ambient alone");
            var (r, g, b, _) = Render("lighting-model-ambient", 0)[x, y];
            shadowed.Add((r, g, b));
        }
        // The three shadows must look plainly different: grey, sea-blue, black.
        Assert.That(shadowed[0].R, Is.GreaterThan(40), $"grey: {shadowed[0]}");
        Assert.That(shadowed[1].B - shadowed[1].R, Is.GreaterThan(60), $"under water: {shadowed[1]}");
        Assert.That(shadowed[2].R + shadowed[2].G + shadowed[2].B, Is.LessThan(10), $"black: {shadowed[2]}");
    }

    [Test]
    public void LightingModelLocalViewer()
    {
        var probes = SphereProbes();
        CheckProbes("lighting-model-local-viewer", 0, ThreeSpheres(ModelLight, new LightModel(), ModelMaterial, ModelMaterial, ModelMaterial), probes[..3]);
        CheckProbes("lighting-model-local-viewer", 0, ThreeSpheres(ModelLight, new LightModel { LocalViewer = true }, ModelMaterial, ModelMaterial, ModelMaterial), probes[3..]);
    }

    [Test]
    public void TwoSidedLightingLightsTheInsideWithTheBackMaterial()
    {
        var image = TestRender.Frame("lighting-model-two-side", 0);
        var camera = new OracleCamera(new V3(0, 5, -7), new V3(0, 0, 0), new V3(0, 1, 0), 60, 400, 300);
        // The ray through each centre passes the cut-off top and meets the inside of the far wall.
        var inside = Enumerable.Range(0, 3).Select(i => { var (x, y) = Pixel(camera, new V3(-3 + 3 * i, 1, 0)); return image[x, y]; }).ToArray();
        Assert.That(inside[0].B, Is.GreaterThan(inside[0].R), "one-sided: the inside uses the front (blue) material");
        foreach (var p in inside[1..])
        {
            Assert.That(p.R, Is.GreaterThan(150), "two-sided: orange back material");
            Assert.That(p.B, Is.LessThan(60), "two-sided: orange back material");
        }
    }
}
