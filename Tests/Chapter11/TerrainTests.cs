using GameApplication.Chapters.C11_AdvancedTopics;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>1.11.12 Terrain: the ground under each pixel is as high as the height map is white.</summary>
[TestOf(typeof(Terrain))]
public sealed class TerrainTests
{
    const int W = 400, H = 300;

    /// <summary>The height the picture asks for at world (x, z): the grey, bilinear between vertices, times MaxHeight.</summary>
    static float ExpectedHeight(float x, float z)
    {
        var map = Asset("heightmap.png");
        // Vertex i sits at x = (i - 31.5) * Spacing; vertex i is texel i, so s = (i + 0.5) / 64.
        float i = x / HeightMap.Spacing + (map.Width - 1) / 2f, j = z / HeightMap.Spacing + (map.Height - 1) / 2f;
        return Bilinear(map, (i + 0.5f) / map.Width, (j + 0.5f) / map.Height, 0) * HeightMap.MaxHeight;
    }

    [TestCase(0)]
    [TestCase(240)]
    public void The_ground_under_each_pixel_is_as_high_as_the_height_map_is_white(int frame)
    {
        var rendered = Render(() => new Terrain(), frame, W, H);
        var view = Terrain.View(frame / 60f);
        var projection = Terrain.Projection(W, H);
        int probes = 0, good = 0;
        float worst = 0;
        for (int y = 5; y < H; y += 10)
            for (int x = 5; x < W; x += 10)
            {
                if (rendered.DepthAt(x, y) >= 1f) continue; // sky
                var p = rendered.WorldAt(x, y, projection, view);
                float error = MathF.Abs(p.Y - ExpectedHeight(p.X, p.Z));
                probes++;
                if (error < 0.15f) good++;
                worst = MathF.Max(worst, error);
            }
        Assert.That(probes, Is.GreaterThan(500), "most of the picture is terrain");
        Assert.That(good, Is.GreaterThanOrEqualTo(probes * 0.98), $"{good} of {probes} probes within 0.15 of the height map's height (worst {worst:F2})");
    }

    [Test]
    public void The_whitest_texel_is_the_highest_vertex()
    {
        var image = Asset("heightmap.png");
        var map = new HeightMap("Assets/heightmap.png");
        int bi = 0, bj = 0;
        for (int j = 0; j < image.Height; j++)
            for (int i = 0; i < image.Width; i++)
                if (image[i, j].R > image[bi, bj].R) (bi, bj) = (i, j);
        Assert.That(map.Height(bi, bj), Is.EqualTo(image[bi, bj].R / 255f * HeightMap.MaxHeight));
        Assert.That(map.Height(0, 0), Is.LessThan(map.Height(bi, bj) / 4), "the dark corner is low");
        Assert.That(map.Normal(bi, bj).Y, Is.GreaterThan(0.9f), "the top of the peak is nearly level");
    }
}
