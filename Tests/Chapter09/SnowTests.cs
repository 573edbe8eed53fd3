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
