using GameApplication.Chapters.C11_AdvancedTopics;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>1.11.12 Terrain multitexturing: each pixel is the mask's mix of grass and dirt.</summary>
[TestOf(typeof(TerrainMultitexture))]
public sealed class TerrainMultitextureTests
{
    const int W = 400, H = 300;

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
