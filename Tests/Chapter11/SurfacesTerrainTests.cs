using GameApplication.Chapters.C11_AdvancedTopics;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>
/// 1.11.15 Terrains and 1.11.1 Multi-Texturing: the ground drawn is where the height map puts it (white =
/// high), and the multitextured pixel is the mask's mix of grass and dirt — neither texture alone.
/// </summary>
public sealed class SurfacesTerrainTests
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

    [Test]
    public void The_multitextured_pixel_is_the_masks_mix_of_grass_and_dirt()
    {
        var mixed = Render(() => new TerrainMultitexture(TerrainLayers.Mixed), 0, W, H);
        var grass = TestRender.Frame(() => new TerrainMultitexture(TerrainLayers.GrassOnly), 0, W, H);
        var dirt = TestRender.Frame(() => new TerrainMultitexture(TerrainLayers.DirtOnly), 0, W, H);
        var mask = Asset("terrain_mask.png");
        var view = Terrain.View(0);
        var projection = Terrain.Projection(W, H);
        int halfway = 0, pure = 0, badMix = 0, sameAsOne = 0, badPure = 0;
        for (int y = 2; y < H; y += 4)
            for (int x = 2; x < W; x += 4)
            {
                if (mixed.DepthAt(x, y) >= 1f) continue;
                var p = mixed.WorldAt(x, y, projection, view);
                float s = (p.X / HeightMap.Spacing + 31.5f) / 63f, t = (p.Z / HeightMap.Spacing + 31.5f) / 63f;
                float m = Bilinear(mask, s, t, 3);
                var (c, g, d) = (mixed.Color[x, y], grass[x, y], dirt[x, y]);
                if (m > 0.35f && m < 0.65f && Delta(g, d) > 40)
                {
                    halfway++;
                    if (Delta(c, g) < 10 || Delta(c, d) < 10) sameAsOne++;
                    int expectR = (int)MathF.Round(d.R * m + g.R * (1 - m)), expectG = (int)MathF.Round(d.G * m + g.G * (1 - m));
                    if (Math.Abs(c.R - expectR) > 12 || Math.Abs(c.G - expectG) > 12) badMix++;
                }
                else if (m < 0.01f || m > 0.99f)
                {
                    pure++;
                    if (Delta(c, m < 0.5f ? g : d) > 3) badPure++;
                }
            }
        Assert.That(halfway, Is.GreaterThan(50), "the view shows the path's soft edges");
        Assert.That(pure, Is.GreaterThan(1000));
        Assert.Multiple(() =>
        {
            Assert.That(sameAsOne, Is.LessThan(halfway / 20), $"{sameAsOne} of {halfway} half-mask pixels equal grass or dirt alone");
            Assert.That(badMix, Is.LessThan(halfway / 20), $"{badMix} of {halfway} half-mask pixels are not mask * dirt + (1 - mask) * grass");
            Assert.That(badPure, Is.LessThan(pure / 100), $"{badPure} of {pure} pixels with mask 0 or 1 are not pure grass or dirt");
        });
    }

    [Test]
    public void Grass_only_on_four_units_is_the_single_texture_terrain_so_the_last_stage_lights_it()
    {
        var single = TestRender.Frame(() => new Terrain(), 0, W, H);
        var grassOnly = TestRender.Frame(() => new TerrainMultitexture(TerrainLayers.GrassOnly), 0, W, H);
        var diff = GameHosting.Imaging.ImageDiff.Compare(single, grassOnly, channelTolerance: 2);
        Assert.That(GameHosting.Imaging.ImageDiff.Passes(diff), Is.True, diff.Describe());
    }
}
