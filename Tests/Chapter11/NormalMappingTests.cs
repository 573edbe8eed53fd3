using GameApplication.Chapters.C11_AdvancedTopics;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>1.11.4 Normal Mapping: each DOT3 pixel is (N·L from the normal map + the ambient) times the brick; the
/// bevels facing away from the light keep the ambient; the vertex-lit quad has one brightness.</summary>
[TestOf(typeof(NormalMapping))]
public sealed class NormalMappingTests
{
    const int W = 400, H = 300;

    [TestCase(0)]
    [TestCase(90)]
    public void Each_DOT3_pixel_is_n_dot_l_from_the_normal_map_times_the_brick(int frame)
    {
        var image = TestRender.Frame("normal-mapping", frame, W, H);
        var normals = Asset("bricks_normal.png");
        var bricks = Asset("bricks.png");
        Vector3 light = NormalMapping.LightDirection(frame / 60f);
        var (left, top, size) = NormalMapping.Quad(0, W, H);
        int probes = 0, bad = 0, shaded = 0, lit = 0;
        string first = "";
        for (int y = (int)top + 2; y < top + size - 2; y += 3)
            for (int x = (int)left + 2; x < left + size - 2; x += 3)
            {
                float s = (x + 0.5f - left) / size, t = (y + 0.5f - top) / size;
                var n = NormalAt(normals, s, t);
                float diffuse = Math.Clamp(Vector3.Dot(n, light), 0f, 1f);
                float expected = MathF.Min(diffuse + NormalMapping.Ambient, 1f) * Bilinear(bricks, s, t, 0) * 255f;
                int actual = image[x, y].R;
                probes++;
                if (diffuse < 0.2f) shaded++;
                if (diffuse > 0.8f) lit++;
                if (MathF.Abs(actual - expected) > 12)
                {
                    bad++;
                    if (first == "") first = $"({x},{y}): N·L {diffuse:F2}, expected red {expected:F0}, got {actual}";
                }
            }
        Assert.That(shaded, Is.GreaterThan(20), "some bevels face away from the light");
        Assert.That(lit, Is.GreaterThan(20), "some bevels face it");
        Assert.That(bad, Is.LessThan(probes / 50), $"{bad} of {probes} pixels are not (N·L + ambient) × brick within 12; first {first}");
    }

    /// <summary>Where a bevel faces away from the light (N·L ≤ 0 by the normal map) the pixel is the ambient times
    /// the brick — not black — and darker than the brick's face lit from the front, so the bumps read there too.</summary>
    [TestCase(0)]
    [TestCase(90)]
    public void Bevels_facing_away_from_the_light_keep_the_ambient(int frame)
    {
        var image = TestRender.Frame("normal-mapping", frame, W, H);
        var normals = Asset("bricks_normal.png");
        var bricks = Asset("bricks.png");
        Vector3 light = NormalMapping.LightDirection(frame / 60f);
        var (left, top, size) = NormalMapping.Quad(0, W, H);
        var away = new List<(int Actual, float Expected)>();
        var flat = new List<int>();
        for (int y = (int)top + 2; y < top + size - 2; y++)
            for (int x = (int)left + 2; x < left + size - 2; x++)
            {
                float s = (x + 0.5f - left) / size, t = (y + 0.5f - top) / size;
                var n = NormalAt(normals, s, t);
                float brick = Bilinear(bricks, s, t, 0);
                if (brick < 0.55f || brick > 0.8f) continue; // mortar is grey-white, bricks red-brown
                if (Vector3.Dot(n, light) <= 0f) away.Add((image[x, y].R, NormalMapping.Ambient * brick * 255f));
                else if (n.Z > 0.99f) flat.Add(image[x, y].R);
            }
        Assert.That(away, Has.Count.GreaterThan(30), $"bevels face away from the light ({away.Count})");
        Assert.That(flat, Has.Count.GreaterThan(100), $"brick faces are flat ({flat.Count})");
        Assert.That(away.Count(p => MathF.Abs(p.Actual - p.Expected) <= 8), Is.GreaterThan(away.Count * 95 / 100),
            $"on the unlit bevels the pixel is {NormalMapping.Ambient} × brick (red about {away.Average(p => p.Expected):F0}); mean {away.Average(p => p.Actual):F0}");
        Assert.That(away.Average(p => p.Actual), Is.LessThan(flat.Average() - 40), "the unlit bevels are darker than the lit faces");
    }

    [Test]
    public void The_vertex_lit_quad_has_one_brightness_for_one_normal()
    {
        var image = TestRender.Frame("normal-mapping", 0, W, H);
        var bricks = Asset("bricks.png");
        var (left, top, size) = NormalMapping.Quad(1, W, H);
        float diffuse = NormalMapping.LightDirection(0).Z + NormalMapping.Ambient; // N = (0, 0, 1), plus the same ambient
        for (float t = 0.1f; t < 1f; t += 0.2f)
            for (float s = 0.1f; s < 1f; s += 0.2f)
            {
                int x = (int)(left + s * size), y = (int)(top + t * size);
                float expected = diffuse * Bilinear(bricks, (x + 0.5f - left) / size, (y + 0.5f - top) / size, 0) * 255f;
                Assert.That(image[x, y].R, Is.EqualTo(expected).Within(10), $"({x},{y})");
            }
    }

    /// <summary>The normal map's normal at (s, t), filtered as GL does, from 0..1 back to −1..1.</summary>
    static Vector3 NormalAt(GameFramework.Imaging.RgbaImage normals, float s, float t) =>
        new(Bilinear(normals, s, t, 0) * 2 - 1, Bilinear(normals, s, t, 1) * 2 - 1, Bilinear(normals, s, t, 2) * 2 - 1);
}
