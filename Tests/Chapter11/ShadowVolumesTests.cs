using GameApplication.Chapters.C11_AdvancedTopics;
using GameHosting;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter11;

/// <summary>1.11.9 Shadow Volumes: at floor points the light cannot see (a ray to it meets the head or the pillar,
/// by our own ray casting) the picture is dark, elsewhere lit; 1.11.10's shadow map draws the same set from the same
/// camera and agrees on every probe; z-pass fails with the camera inside the shadow.</summary>
[TestOf(typeof(ShadowVolumes))]
public sealed class ShadowVolumesTests
{
    // Between the ambient-only floor (0.3 × 0.85 × 255 ≈ 65) and the dimmest lit floor (≈ 150).
    internal const int Threshold = 105;

    internal sealed record Probe(Vector3 World, (int X, int Y) Pixel, bool Shadowed);

    /// <summary>Floor points on a grid that the camera sees, away from shadow edges (all four neighbours 0.12
    /// away agree), with whether the light is blocked.</summary>
    internal static List<Probe> Probes(int frame)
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

    [TestCase(0)]
    [TestCase(240)]
    public void FloorIsDarkExactlyWhereTheLightIsBlocked(int frame) => AssertFloorDarkWhereTheLightIsBlocked("shadow-volumes", frame);

    /// <summary>The floor probes of <paramref name="frame"/> are dark in <paramref name="sceneId"/> exactly where the ray casts say the light is blocked.</summary>
    internal static void AssertFloorDarkWhereTheLightIsBlocked(string sceneId, int frame)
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

    /// <summary>
    /// The front cap (the caster's lit triangles) closes each volume towards the light. Z-fail counts the faces behind
    /// the visible surface, so on a caster's own lit side the back cap behind it adds 1 and only the front cap, at the
    /// surface's depth, takes it away again: without it the head's lit side goes dark. Probes at the centres of the
    /// head's triangles that face the light and the camera, where our ray casts see both, must be about as bright as
    /// the shadow map draws them (two may fall on an edge the two rasterise differently).
    /// </summary>
    [Test]
    public void ZFailLeavesTheCastersLitSideLit()
    {
        const int frame = 0; // the high camera sees the head's lit side (at 240 it looks along the floor from inside the shadow)
        var (eye, target) = ShadowStage.CameraAt(frame * SceneDriver.FixedTimestep);
        var head = ShadowsGeometry.Head;
        var volumes = TestRender.Frame("shadow-volumes", frame);
        var map = TestRender.Frame("shadow-mapping", frame);
        var probes = new List<(Vector3 World, (int X, int Y) Pixel)>();
        for (int t = 0; t < head.TriangleCount; t++)
        {
            Vector3 a = head.Vertices[head.Triangles[t * 3]], b = head.Vertices[head.Triangles[t * 3 + 1]], c = head.Vertices[head.Triangles[t * 3 + 2]];
            Vector3 n = Vector3.Cross(b - a, c - a);
            if (n.Length < 1e-6f) continue; // too small to hold a probe pixel
            n = Vector3.Normalize(n);
            Vector3 p = (a + b + c) * (1.0f / 3), off = p + n * 0.01f; // just outside, so its own triangle does not block the rays
            if (Vector3.Dot(Vector3.Normalize(ShadowStage.FixedLight - p), n) < 0.3f || Vector3.Dot(Vector3.Normalize(eye - p), n) < 0.3f) continue;
            if (ShadowsGeometry.Blocked(off, ShadowStage.FixedLight) || ShadowsGeometry.Blocked(eye, off)) continue;
            var pixel = ShadowsGeometry.ToPixel(p, eye, target);
            if (pixel.X < 0 || pixel.Y < 0 || pixel.X >= TestRender.Width || pixel.Y >= TestRender.Height) continue;
            probes.Add((p, pixel));
        }
        Assert.That(probes, Has.Count.GreaterThan(20), "probes on the head's lit side");
        var dark = probes.Where(p => ShadowsGeometry.Brightest(volumes, p.Pixel) < ShadowsGeometry.Brightest(map, p.Pixel) * 0.8)
            .Select(p => $"{p.World} pixel {p.Pixel}: volumes {volumes[p.Pixel.X, p.Pixel.Y]}, map {map[p.Pixel.X, p.Pixel.Y]}").ToList();
        // With the cap all 70 probes are lit; without it 13 go dark (where the view ray behind the face leaves the
        // volume through its back, not through the head's own unlit side).
        Assert.That(dark.Count, Is.LessThanOrEqualTo(2),
            $"frame {frame}: {dark.Count} of {probes.Count} probes on the head's lit side are dark in the shadow volumes (is the front cap drawn?):" + Environment.NewLine + string.Join(Environment.NewLine, dark.Take(10)));
    }

    /// <summary>Frame 0 (the high camera): the light's marker is where our projection puts it and the shadow falls
    /// away from it. (At frame 240 the camera stands in the head's shadow: the head is between it and the light, so
    /// no camera there can see the light.)</summary>
    [Test]
    public void TheLightIsOnScreenAndTheShadowFallsAwayFromIt() => AssertTheLightIsOnScreenAndTheShadowFallsAwayFromIt("shadow-volumes");

    internal static void AssertTheLightIsOnScreenAndTheShadowFallsAwayFromIt(string sceneId)
    {
        var image = TestRender.Frame(sceneId, 0);
        var (eye, target) = ShadowStage.CameraAt(0);
        ShadowsGeometry.AssertLightMarkerAt(image, ShadowStage.FixedLight, eye, target, $"{sceneId} frame 0");
        ShadowsGeometry.AssertShadowFallsAwayFromTheLight(image, ShadowStage.FixedLight, eye, target, $"{sceneId} frame 0");
    }

    [Test]
    public void TheHeadShadowsItself() => AssertTheHeadShadowsItself("shadow-volumes");

    /// <summary>
    /// Self-shadowing: triangles of the head that face the light and the camera but whose light is blocked by another
    /// part of the head (the ears, the snout, the cap — by our ray casts from points over each triangle) are as dark as the
    /// ambient-only pass; those the light reaches are lit. At 800×600, frame 0, so the shadowed patches hold pixels.
    /// </summary>
    internal static void AssertTheHeadShadowsItself(string sceneId)
    {
        const int w = 800, h = 600;
        var (eye, target) = ShadowStage.CameraAt(0);
        var image = TestRender.Frame(sceneId, 0, w, h);
        var head = ShadowsGeometry.Head;
        var light = ShadowStage.FixedLight;
        var shadowed = new List<string>();
        var lit = new List<string>();
        int shadowedDark = 0, litBright = 0;
        for (int t = 0; t < head.TriangleCount; t++)
        {
            Vector3 a = head.Vertices[head.Triangles[t * 3]], b = head.Vertices[head.Triangles[t * 3 + 1]], c = head.Vertices[head.Triangles[t * 3 + 2]];
            Vector3 n = Vector3.Cross(b - a, c - a);
            if (n.Length < 1e-6f) continue;
            n = Vector3.Normalize(n);
            Vector3 p = (a + b + c) * (1.0f / 3);
            float diffuse = Vector3.Dot(Vector3.Normalize(light - p), n);
            if (diffuse < 0.15f || Vector3.Dot(Vector3.Normalize(eye - p), n) < 0.3f) continue;
            // What light 0 adds to the head's red where it reaches: 0.8 × N·L × 0.95 × 255.
            float added = 0.8f * diffuse * 0.95f * 255;
            // Points over the triangle, just outside the surface; each with two neighbours 0.03 away, so a point on a
            // shadow's edge is left out.
            Vector3 e1 = Vector3.Normalize(b - a), e2 = Vector3.Normalize(Vector3.Cross(n, e1));
            for (float u = 0.1f; u < 0.95f; u += 0.2f)
                for (float v = 0.1f; u + v < 0.95f; v += 0.2f)
                {
                    Vector3 q = a + (b - a) * u + (c - a) * v + n * 0.01f;
                    if (ShadowsGeometry.Blocked(eye, q)) continue;
                    var near = new[] { q, q + e1 * 0.03f, q - e1 * 0.03f, q + e2 * 0.03f, q - e2 * 0.03f };
                    int blocked = near.Count(x => ShadowsGeometry.Blocked(x, light));
                    if (blocked != 0 && blocked != near.Length) continue;
                    var pixel = ShadowsGeometry.ToPixel(q, eye, target, w, h);
                    int red = image[pixel.X, pixel.Y].R;
                    if (blocked > 0) { shadowed.Add($"{q} pixel {pixel} red {red}"); if (red < AmbientHeadRed + 0.4f * added) shadowedDark++; }
                    else { lit.Add($"{q} pixel {pixel} red {red}"); if (red > AmbientHeadRed + 0.6f * added) litBright++; }
                }
        }
        Assert.That(shadowed, Has.Count.GreaterThanOrEqualTo(8), $"{sceneId}: points facing the light that the head itself hides from it ({shadowed.Count}, lit {lit.Count})");
        Assert.That(lit, Has.Count.GreaterThan(50), $"{sceneId}: points the light reaches");
        Assert.Multiple(() =>
        {
            Assert.That(shadowedDark, Is.GreaterThanOrEqualTo(shadowed.Count * 8 / 10),
                $"{sceneId}: the head's self-shadowed triangles are ambient-dark (red about {AmbientHeadRed}):" + Environment.NewLine + string.Join(Environment.NewLine, shadowed));
            Assert.That(litBright, Is.GreaterThanOrEqualTo(lit.Count * 9 / 10), $"{sceneId}: the lit ones are bright");
        });
    }

    /// <summary>The head's red under the ambient alone: 0.3 × 0.95 × 255.</summary>
    const int AmbientHeadRed = 73;
}
