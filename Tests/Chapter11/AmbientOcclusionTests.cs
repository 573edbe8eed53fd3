using GameApplication.Chapters.C11_AdvancedTopics;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>1.11.6 Ambient Occlusion: the scene's boxes are the ones the map was baked for, and the floor darkens by the map's value.</summary>
[TestOf(typeof(AmbientOcclusion))]
public sealed class AmbientOcclusionTests
{
    const int W = 400, H = 300;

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

    /// <summary>
    /// Banding: on the open floor (texels at least 0.4 units from every box, where the occlusion changes smoothly)
    /// the largest second difference between neighbouring texels, |v(i−1) − 2v(i) + v(i+1)| along rows and columns, in
    /// grey levels. A smooth map has small ones; contour bands are steps, each a second difference as big as the step.
    /// The map baked with 69 fixed directions for every texel measured 27 (largest step 22); the ~800 turned
    /// per texel measure 10 (largest step 9), the curvature of the occlusion itself near the boxes.
    /// </summary>
    [Test]
    public void The_ao_map_has_no_bands_on_the_open_floor()
    {
        var (second, first) = Banding(Asset("ao_floor.png"));
        Assert.That(second, Is.LessThanOrEqualTo(12), $"largest second difference {second} grey levels (largest step {first})");
    }

    internal static (int Second, int First) Banding(GameFramework.Imaging.RgbaImage ao)
    {
        int n = ao.Width;
        double Coord(int i) => -AmbientOcclusion.FloorHalf + (i + 0.5) * 2 * AmbientOcclusion.FloorHalf / n;
        bool Open(int col, int row)
        {
            double x = Coord(col), z = Coord(row);
            return AssetGen.SurfaceAssets.AoBoxes.All(b =>
            {
                double dx = Math.Max(Math.Max(b.X - x, x - (b.X + b.W)), 0), dz = Math.Max(Math.Max(b.Z - z, z - (b.Z + b.D)), 0);
                return dx * dx + dz * dz >= 0.4 * 0.4;
            });
        }
        int second = 0, first = 0;
        for (int row = 1; row < n - 1; row++)
            for (int col = 1; col < n - 1; col++)
            {
                if (!Open(col, row)) continue;
                int v = ao[col, row].R;
                if (Open(col - 1, row) && Open(col + 1, row))
                {
                    second = Math.Max(second, Math.Abs(ao[col - 1, row].R - 2 * v + ao[col + 1, row].R));
                    first = Math.Max(first, Math.Abs(ao[col + 1, row].R - v));
                }
                if (Open(col, row - 1) && Open(col, row + 1))
                {
                    second = Math.Max(second, Math.Abs(ao[col, row - 1].R - 2 * v + ao[col, row + 1].R));
                    first = Math.Max(first, Math.Abs(ao[col, row + 1].R - v));
                }
            }
        return (second, first);
    }
}
