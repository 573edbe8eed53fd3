using GameApplication.Chapters.C11_AdvancedTopics;
using GameHosting;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using Tests.Support;
using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>1.11.13 Particles: the fire only ever adds light; flames die within their life.</summary>
[TestOf(typeof(FireAndRain))]
public sealed class FireAndRainTests
{
    const int W = 400, H = 300;

    [Test]
    public void Fire_only_adds_light_to_what_is_behind_it()
    {
        var without = TestRender.Frame(() => new FireAndRain(fire: false, rain: false), 120, W, H);
        var with = TestRender.Frame(() => new FireAndRain(fire: true, rain: false), 120, W, H);
        int darker = 0, brighter = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
            {
                var (a, b) = (with[x, y], without[x, y]);
                if (a.R < b.R || a.G < b.G || a.B < b.B) darker++;
                if (a.R + a.G + a.B > b.R + b.G + b.B + 300) brighter++;
            }
        Assert.That(darker, Is.Zero, "additive blending never darkens a channel");
        Assert.That(brighter, Is.GreaterThan(300), "the fire is much brighter than the dusk behind it");
    }

    [Test]
    public void Flames_die_within_their_life_and_the_fire_goes_out_when_emission_stops()
    {
        var fire = new FireParticleSystem(400, new Vector3(0, 0, 0), seed: 3);
        for (int i = 0; i < 600; i++) fire.Update(1f / 60f);
        int steady = fire.ParticleCount;
        Assert.That(steady, Is.InRange(FireParticleSystem.FlamesPerSecond * 0.8f, FireParticleSystem.FlamesPerSecond * FireParticleSystem.MaxLife),
            "births and deaths balance: about rate × mean life are alive");
        for (int i = 0; i < steady; i++) Assert.That(fire.AgeOf(i), Is.LessThan(fire.LifeOf(i)), $"particle {i} is past its life");
        fire.Emitting = false;
        for (int i = 0; i < (int)(FireParticleSystem.MaxLife * 60) + 2; i++) fire.Update(1f / 60f);
        Assert.That(fire.ParticleCount, Is.Zero, "every flame has died");
    }
}
