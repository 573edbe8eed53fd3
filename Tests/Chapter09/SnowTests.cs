using GameApplication.Chapters.C08_TextureMapping;
using GameApplication.Chapters.C09_Particles;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using GameFramework.Particles;
using Math_Implementation;
using Tests.Support;
using GameHosting.Imaging;

namespace Tests.Chapter09;

/// <summary>
/// 1.9.2.3: the snowstorm's numbers (emission arithmetic, ranges, lifetimes, steady state) and
/// its picture: flakes where our matrices put them, over the world and under the UI.
/// </summary>
public class SnowTests
{
    OffscreenContext context = null!;

    [SetUp]
    public void SetUp()
    {
        context = new OffscreenContext(8, 8);
        TextureManager.Instance.Initialize();
    }

    [TearDown]
    public void TearDown()
    {
        TextureManager.Instance.Shutdown();
        context.Dispose();
    }

    static SnowstormParticleSystem NewSnow(int seed = 1) => new(5000, new Vector3(0, 0, 0), new Vector3(10, 10, 10), seed);

    static void Run(ParticleSystem system, int updates)
    {
        for (int i = 0; i < updates; i++) system.Update(1f / 60f);
    }

    [Test]
    public void One_tenth_of_a_second_from_empty_spawns_50()
    {
        var snow = NewSnow();
        snow.Update(0.1f);
        Assert.That(snow.ParticleCount, Is.EqualTo(50));
        snow.Shutdown();
    }

    [Test]
    public void Sixty_small_steps_spawn_500_give_or_take_float_truncation()
    {
        var snow = NewSnow();
        Run(snow, 60);
        // No flake can die in the first second: the fastest needs 10 / 2 = 5 s.
        Assert.That(snow.ParticleCount, Is.InRange(499, 500));
        snow.Shutdown();
    }

    [Test]
    public void New_flakes_start_inside_the_stated_ranges()
    {
        var snow = NewSnow();
        snow.Update(1f);
        Assert.That(snow.ParticleCount, Is.EqualTo(500));
        foreach (var p in snow.LiveParticles)
        {
            // Emitted at the end of the update: not moved yet.
            var start = p.position;
            Assert.That(start.X, Is.InRange(0f, 10f));
            Assert.That(start.Y, Is.EqualTo(10f).Within(1e-4));
            Assert.That(start.Z, Is.InRange(0f, 10f));
            Assert.That(p.size, Is.GreaterThanOrEqualTo(0.25f).And.LessThan(0.5f));
            Assert.That(p.velocity.X, Is.GreaterThanOrEqualTo(0f).And.LessThan(0.2f));
            Assert.That(p.velocity.Y, Is.GreaterThanOrEqualTo(-2f).And.LessThan(-1.5f));
            Assert.That(p.velocity.Z, Is.GreaterThanOrEqualTo(0f).And.LessThan(0.2f));
        }
        snow.Shutdown();
    }

    [Test]
    public void Flakes_die_at_the_bottom_and_the_box_settles_near_2900()
    {
        var snow = NewSnow();
        Run(snow, 60 * 5);
        // Before 5 s nothing has landed: 5 s of emission are all alive.
        Assert.That(snow.ParticleCount, Is.InRange(2495, 2500));
        Run(snow, 60 * 5);
        // Steady state: 500/s times the mean lifetime 10 ln(2/1.5) / 0.5 = 5.75 s.
        Assert.That(snow.ParticleCount, Is.InRange(2800, 2960));
        Assert.That(snow.LiveParticles.All(p => p.position.Y > 0), Is.True, "no live flake at or below the origin");
        Assert.That(snow.LiveParticles.Count(), Is.EqualTo(snow.ParticleCount));
        Assert.That(snow.Emit(0), Is.Zero);
        Assert.That(snow.ParticleCount, Is.LessThan(snow.MaxParticles), "the pool of 5000 is never full");
        snow.Shutdown();
    }

    [Test]
    public void The_same_seed_gives_the_same_storm_and_another_seed_another()
    {
        var a = NewSnow(7);
        var b = NewSnow(7);
        var c = NewSnow(8);
        Run(a, 200);
        Run(b, 200);
        Run(c, 200);
        Assert.That(a.LiveParticles.Select(p => p.position), Is.EqualTo(b.LiveParticles.Select(p => p.position)));
        Assert.That(a.LiveParticles.Select(p => p.position), Is.Not.EqualTo(c.LiveParticles.Select(p => p.position)));
        foreach (var s in new[] { a, b, c }) s.Shutdown();
    }

    [Test]
    public void Shutdown_gives_the_texture_back()
    {
        int before = TextureManager.Instance.LoadedCount;
        var snow = NewSnow();
        Assert.That(TextureManager.Instance.LoadedCount, Is.EqualTo(before + 1));
        snow.Shutdown();
        Assert.That(TextureManager.Instance.LoadedCount, Is.EqualTo(before));
    }
}

/// <summary>The snow scene's pictures, checked against its own particles projected with our matrices.</summary>
public class SnowRenderTests
{
    static (int X, int Y) PixelOf(Vector3 world)
    {
        var viewProjection = Matrix4.Perspective(60, 4f / 3f, 0.01f, 1000) * TexturedPlanes.View;
        var ndc = Matrix4.MultiplyPoint(viewProjection, world);
        return TestRender.NdcToPixel(ndc.X, ndc.Y);
    }

    [Test]
    public void Flakes_show_white_where_our_matrices_put_them_over_open_sky()
    {
        var empty = TestRender.Frame("snow", 0); // no update yet: no flakes, the world and UI alone
        SnowExample scene = null!;
        var image = TestRender.Frame(() => scene = new SnowExample(), 480);
        int checkedFlakes = 0, white = 0;
        foreach (var p in scene.Snow.LiveParticles)
        {
            // The texel at the middle of the star is opaque white.
            var (x, y) = PixelOf(p.position + new Vector3(p.size / 2, -p.size / 2, 0));
            if (x < 2 || y < 2 || x >= 398 || y >= 298) continue;
            if (!(empty[x, y] is var (r0, g0, b0, _) && (r0, g0, b0) == Pixels.CadetBlue)) continue; // only over open sky
            checkedFlakes++;
            // A 4-pixel flake's opaque middle is under a pixel wide and, without mipmaps, a pixel samples one
            // point of the 128x128 star (possibly between its arms): look at the 3x3 pixels around it and
            // expect most, not all, flakes to show.
            bool isWhite = false;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++)
                    if (image[x + dx, y + dy] is var (r, g, b, _) && r > 200 && g > 200 && b > 200) isWhite = true;
            if (isWhite) white++;
        }
        Assert.That(checkedFlakes, Is.GreaterThan(300), "plenty of flakes in front of the sky");
        Assert.That(white, Is.GreaterThan(checkedFlakes * 0.9), $"{white} of {checkedFlakes} flake centres are white");
    }

    [Test]
    public void The_ui_stays_on_top_of_the_snow()
    {
        var empty = TestRender.Frame("snow", 0);
        var full = TestRender.Frame("snow", 480);
        // Over the health bar (top-left, 10..220 x 10..53, in front of the snow cloud) every clearly
        // opaque UI pixel — far from the sky colour behind it — is the same with and without snow.
        int opaque = 0, changed = 0;
        for (int y = 10; y < 53; y++)
            for (int x = 10; x < 220; x++)
            {
                var (r, g, b, _) = empty[x, y];
                if (Math.Abs(r - 95) + Math.Abs(g - 158) + Math.Abs(b - 160) < 150) continue;
                opaque++;
                if (full[x, y] != empty[x, y]) changed++;
            }
        Assert.That(opaque, Is.GreaterThan(3000));
        // Only the art's soft edges (partly transparent texels) may let some snow through.
        Assert.That(changed, Is.LessThan(opaque / 100), $"{changed} of {opaque} opaque UI pixels changed under the snow");
        var sky = ImageDiff.Compare(Crop(empty, 230, 0, 170, 60), Crop(full, 230, 0, 170, 60), channelTolerance: 0);
        Assert.That(sky.DifferingPixels, Is.GreaterThan(500), "the snow does fall in the sky to the right of the bar");
    }

    static RgbaImage Crop(RgbaImage image, int x0, int y0, int w, int h)
    {
        var result = new RgbaImage(w, h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                result[x, y] = image[x0 + x, y0 + y];
        return result;
    }
}
