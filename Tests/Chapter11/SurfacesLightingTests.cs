using GameApplication.Chapters.C11_AdvancedTopics;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>
/// 1.11.4 Normal Mapping and 1.11.6 Ambient Occlusion: the DOT3 pixel is N·L of the normal map's texel (an
/// oracle computed here) times the brick colour, and the AO frame is darker than the plain one by the AO
/// map's value, exactly where the map is dark.
/// </summary>
public sealed class SurfacesLightingTests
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
                var n = new Vector3(Bilinear(normals, s, t, 0) * 2 - 1, Bilinear(normals, s, t, 1) * 2 - 1, Bilinear(normals, s, t, 2) * 2 - 1);
                float diffuse = Math.Clamp(Vector3.Dot(n, light), 0f, 1f);
                float expected = diffuse * Bilinear(bricks, s, t, 0) * 255f;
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
        Assert.That(bad, Is.LessThan(probes / 50), $"{bad} of {probes} pixels are not N·L × brick within 12; first {first}");
    }

    [Test]
    public void The_vertex_lit_quad_has_one_brightness_for_one_normal()
    {
        var image = TestRender.Frame("normal-mapping", 0, W, H);
        var bricks = Asset("bricks.png");
        var (left, top, size) = NormalMapping.Quad(1, W, H);
        float diffuse = NormalMapping.LightDirection(0).Z; // N = (0, 0, 1)
        for (float t = 0.1f; t < 1f; t += 0.2f)
            for (float s = 0.1f; s < 1f; s += 0.2f)
            {
                int x = (int)(left + s * size), y = (int)(top + t * size);
                float expected = diffuse * Bilinear(bricks, (x + 0.5f - left) / size, (y + 0.5f - top) / size, 0) * 255f;
                Assert.That(image[x, y].R, Is.EqualTo(expected).Within(10), $"({x},{y})");
            }
    }

    [Test]
    public void The_scenes_box_list_is_the_one_the_ao_map_was_baked_for()
    {
        Assert.That(AmbientOcclusion.Boxes.Length, Is.EqualTo(AssetGen.SurfaceAssets.AoBoxes.Length));
        for (int i = 0; i < AmbientOcclusion.Boxes.Length; i++)
        {
            var (a, b) = (AmbientOcclusion.Boxes[i], AssetGen.SurfaceAssets.AoBoxes[i]);
            Assert.That(new double[] { a.X, a.Z, a.W, a.D, a.H }, Is.EqualTo(new[] { b.X, b.Z, b.W, b.D, b.H }).Within(1e-6), $"box {i}");
        }
        Assert.That(AmbientOcclusion.FloorHalf, Is.EqualTo(AssetGen.SurfaceAssets.FloorHalf));
    }

    [Test]
    public void With_ao_the_floor_is_darker_by_the_maps_value_and_only_where_the_map_is_dark()
    {
        var on = Render(() => new AmbientOcclusion(occlusion: true), 0, W, H);
        var off = TestRender.Frame(() => new AmbientOcclusion(occlusion: false), 0, W, H);
        var map = Asset("ao_floor.png");
        var projection = AmbientOcclusion.Projection(W, H);
        int dark = 0, badDark = 0, open = 0, badOpen = 0, boxes = 0, badBoxes = 0;
        for (int y = 1; y < H; y += 2)
            for (int x = 1; x < W; x += 2)
            {
                if (on.DepthAt(x, y) >= 1f) continue;
                var p = on.WorldAt(x, y, projection, AmbientOcclusion.View);
                var (a, b) = (on.Color[x, y], off[x, y]);
                if (p.Y > 0.02f)
                {
                    boxes++;
                    if (Delta(a, b) > 0) badBoxes++;
                    continue;
                }
                float ao = Bilinear(map, (p.X + AmbientOcclusion.FloorHalf) / (2 * AmbientOcclusion.FloorHalf),
                    (p.Z + AmbientOcclusion.FloorHalf) / (2 * AmbientOcclusion.FloorHalf), 0);
                if (ao > 0.98f)
                {
                    open++;
                    if (Delta(a, b) > 3) badOpen++;
                }
                else if (ao < 0.7f && b.G > 60)
                {
                    dark++;
                    if (MathF.Abs(a.G - b.G * ao) > 8) badDark++; // a few sit on the map's sharp edges under the boxes
                }
            }
        Assert.That(dark, Is.GreaterThan(100), "the view shows the dark corners by the boxes");
        Assert.That(open, Is.GreaterThan(200), "and open floor");
        Assert.Multiple(() =>
        {
            Assert.That(badDark, Is.LessThan(dark / 10), $"{badDark} of {dark} floor pixels where the map is dark are not off × AO within 8");
            Assert.That(badOpen, Is.LessThan(open / 50), $"{badOpen} of {open} floor pixels where the map is white changed");
            Assert.That(badBoxes, Is.Zero, $"{badBoxes} of {boxes} box pixels changed: AO is only on the floor");
        });
    }
}
