using GameApplication.Chapters.C11_AdvancedTopics;
using GameHosting;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter11;

/// <summary>1.11.9 and 1.11.10 draw the same set from the same camera: at floor points the light cannot see
/// (a ray to it meets the head or the pillar, by our own ray casting) both pictures are dark, elsewhere lit.</summary>
public class ShadowsVolumeMapTests
{
    // Between the ambient-only floor (0.3 × 0.85 × 255 ≈ 65) and the dimmest lit floor (≈ 150).
    const int Threshold = 105;

    sealed record Probe(Vector3 World, (int X, int Y) Pixel, bool Shadowed);

    /// <summary>Floor points on a grid that the camera sees, away from shadow edges (all four neighbours 0.12
    /// away agree), with whether the light is blocked.</summary>
    static List<Probe> Probes(int frame)
    {
        var (eye, target) = ShadowStage.CameraAt(frame * SceneDriver.FixedTimestep);
        var probes = new List<Probe>();
        for (float x = -2.8f; x <= 2.81f; x += 0.2f)
            for (float z = -2.8f; z <= 2.81f; z += 0.2f)
            {
                var p = new Vector3(x, 0, z);
                var pixel = ShadowsGeometry.ToPixel(p, eye, target);
                if (pixel.X < 2 || pixel.Y < 2 || pixel.X >= TestRender.Width - 2 || pixel.Y >= TestRender.Height - 2) continue;
                if (Vector3.Dot(p - eye, Vector3.Normalize(target - eye)) < 0.3f) continue; // behind or at the near plane
                if (ShadowsGeometry.Blocked(eye, p)) continue;                           // hidden from the camera
                bool shadowed = ShadowsGeometry.Blocked(p, ShadowStage.FixedLight);
                const float e = 0.12f;
                var around = new[] { new Vector3(e, 0, 0), new Vector3(-e, 0, 0), new Vector3(0, 0, e), new Vector3(0, 0, -e) };
                if (around.Any(d => ShadowsGeometry.Blocked(p + d, ShadowStage.FixedLight) != shadowed)) continue;
                if (around.Any(d => ShadowsGeometry.Blocked(eye, p + d))) continue;
                probes.Add(new Probe(p, pixel, shadowed));
            }
        return probes;
    }

    [TestCase("shadow-volumes", 0)]
    [TestCase("shadow-volumes", 240)]
    [TestCase("shadow-mapping", 0)]
    [TestCase("shadow-mapping", 240)]
    public void FloorIsDarkExactlyWhereTheLightIsBlocked(string sceneId, int frame)
    {
        var probes = Probes(frame);
        Assert.That(probes.Count(p => p.Shadowed), Is.GreaterThan(10), "probes in the shadow");
        Assert.That(probes.Count(p => !p.Shadowed), Is.GreaterThan(10), "probes in the light");
        var image = TestRender.Frame(sceneId, frame);
        var wrong = probes.Where(p => ShadowsGeometry.Brightest(image, p.Pixel) < Threshold != p.Shadowed)
            .Select(p => $"{p.World} pixel {p.Pixel} {(p.Shadowed ? "should be dark" : "should be lit")}, got {image[p.Pixel.X, p.Pixel.Y]}").ToList();
        Assert.That(wrong, Is.Empty, $"{sceneId} frame {frame}: {wrong.Count} of {probes.Count} probes disagree with the ray casts");
    }

    [TestCase(0)]
    [TestCase(240)]
    public void VolumesAndMapAgreeOnEveryProbe(int frame)
    {
        var volumes = TestRender.Frame("shadow-volumes", frame);
        var map = TestRender.Frame("shadow-mapping", frame);
        var probes = Probes(frame);
        var disagree = probes.Where(p => ShadowsGeometry.Brightest(volumes, p.Pixel) < Threshold != ShadowsGeometry.Brightest(map, p.Pixel) < Threshold)
            .Select(p => $"{p.World} pixel {p.Pixel}: volumes {volumes[p.Pixel.X, p.Pixel.Y]}, map {map[p.Pixel.X, p.Pixel.Y]}").ToList();
        Assert.That(disagree, Is.Empty, $"frame {frame}: the two techniques disagree on {disagree.Count} of {probes.Count} probes");
    }

    /// <summary>Frame 240 puts the camera inside the head's shadow volume: z-pass inverts the shadows there.</summary>
    [Test]
    public void ZPassFailsInsideTheShadowWhereZFailDoesNot()
    {
        var probes = Probes(240);
        var zPass = TestRender.Frame("shadow-volumes-zpass", 240);
        int wrong = probes.Count(p => ShadowsGeometry.Brightest(zPass, p.Pixel) < Threshold != p.Shadowed);
        Assert.That(wrong, Is.GreaterThan(probes.Count / 2), "z-pass gets most probes wrong with the near plane inside the volume");
        var outside = TestRender.Frame("shadow-volumes-zpass", 0);
        Assert.That(Probes(0).Count(p => ShadowsGeometry.Brightest(outside, p.Pixel) < Threshold != p.Shadowed), Is.Zero,
            "from outside every volume z-pass is right too");
    }
}
