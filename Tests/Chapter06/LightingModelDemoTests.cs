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

    /// <summary>
    /// Where each sphere's highlight is, from our maths: the point whose normal is H, the half-way vector between the
    /// light (0, 1, 1) and the eye. The infinite viewer takes the eye straight along +Z in eye space, so H is one vector
    /// for every sphere; the local viewer takes the direction to the real eye from the point itself (solved by
    /// iteration, as the point depends on its normal).
    /// </summary>
    static (double X, double Y) HighlightPixel(OracleCamera camera, V3 centre, bool localViewer)
    {
        V3 toLight = new V3(0, 1, 1).Normalized, normal = (toLight + new V3(0, 0, 1)).Normalized;
        V3 centreEye = camera.ToEye(centre);
        for (int i = 0; localViewer && i < 50; ++i)
            normal = (toLight + (-(centreEye + normal)).Normalized).Normalized;
        return camera.ToPixel(centre + WorldDirection(camera, normal));
    }

    /// <summary>The middle of a sphere's highlight as rendered: the centroid of the pixels near its centre whose red
    /// channel, which the blue material's diffuse keeps low, is lifted to 240 or more by the white specular.</summary>
    static (double X, double Y) RenderedHighlight(GameFramework.Imaging.RgbaImage image, OracleCamera camera, V3 centre)
    {
        var (cx, cy) = camera.ToPixel(centre);
        double sx = 0, sy = 0;
        int n = 0;
        for (int y = (int)cy - 55; y <= cy + 55; ++y)
            for (int x = (int)cx - 55; x <= cx + 55; ++x)
                if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= 55 * 55 && image[x, y].R >= 240) { sx += x + 0.5; sy += y + 0.5; ++n; }
        Assert.That(n, Is.GreaterThan(20), $"a highlight on the sphere at {centre}");
        return (sx / n, sy / n);
    }

    /// <summary>
    /// The local viewer and its twin: in the twin every highlight is where the infinite viewer puts it; with the local
    /// viewer the centre and left spheres' highlights move to where the real eye puts them (about 12 px at 800×600),
    /// the right sphere's stays. Each rendered highlight is within 3 px of its own prediction and nearer it than the
    /// other model's.
    /// </summary>
    [TestCase("lighting-model-infinite-viewer", false, false, false)]
    [TestCase("lighting-model-local-viewer", false, true, true)]
    public void HighlightsSitWhereTheViewerModelPutsThem(string id, bool sphere1Local, bool sphere2Local, bool sphere3Local)
    {
        var camera = new OracleCamera(new V3(0, 5, -7), new V3(0, 0, 0), new V3(0, 1, 0), 60, TestRender.GoldenWidth, TestRender.GoldenHeight);
        var image = TestRender.Frame(id, 0, TestRender.GoldenWidth, TestRender.GoldenHeight);
        bool[] local = [sphere1Local, sphere2Local, sphere3Local];
        for (int i = 0; i < 3; ++i)
        {
            var centre = new V3(-3 + 3 * i, 1, 0);
            var own = HighlightPixel(camera, centre, local[i]);
            var other = HighlightPixel(camera, centre, !local[i]);
            var (x, y) = RenderedHighlight(image, camera, centre);
            double toOwn = Math.Sqrt((x - own.X) * (x - own.X) + (y - own.Y) * (y - own.Y));
            double toOther = Math.Sqrt((x - other.X) * (x - other.X) + (y - other.Y) * (y - other.Y));
            TestContext.Out.WriteLine($"{id} sphere {i + 1}: rendered ({x:0.0},{y:0.0}), {(local[i] ? "local" : "infinite")} viewer predicts ({own.X:0.0},{own.Y:0.0}) [{toOwn:0.0} px], the other ({other.X:0.0},{other.Y:0.0}) [{toOther:0.0} px]");
            Assert.That(toOwn, Is.LessThan(3), $"sphere {i + 1}: the highlight where its viewer model puts it");
            Assert.That(toOwn, Is.LessThan(toOther), $"sphere {i + 1}: nearer its own model's highlight than the other's");
        }
    }
}
