using GameApplication.Chapters.C11_AdvancedTopics;
using GameHosting;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using Tests.Support;
using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>
/// 1.11.5 Specular Mapping and 1.11.13 Particles: the specular pass is scaled by the map texel by texel; the
/// fire only ever adds light; flames die; and every surface scene hands GL back as it found it.
/// </summary>
public sealed class SurfacesEffectsTests
{
    const int W = 400, H = 300;

    [Test]
    public void The_specular_pass_is_the_plain_highlight_times_the_specular_map()
    {
        int frame = 60;
        var diffuse = Render(() => new SpecularMap(specular: false), frame, W, H);
        var plain = TestRender.Frame(() => new SpecularMap(map: false), frame, W, H);
        var mapped = TestRender.Frame(() => new SpecularMap(map: true), frame, W, H);
        var map = Asset("tiles_specular.png");
        var projection = SpecularMap.Projection(W, H);
        int highlight = 0, bad = 0, wet = 0, dry = 0;
        string first = "";
        for (int y = 1; y < H; y += 2)
            for (int x = 1; x < W; x += 2)
            {
                if (diffuse.DepthAt(x, y) >= 1f) continue;
                int baseG = diffuse.Color[x, y].G, plainAdd = plain[x, y].G - baseG, mappedAdd = mapped[x, y].G - baseG;
                if (plainAdd < 40 || plain[x, y].G >= 250) continue; // in the highlight, not saturated
                var p = diffuse.WorldAt(x, y, projection, SpecularMap.View);
                float s = Bilinear(map, (p.X + SpecularMap.FloorHalf) / (2 * SpecularMap.FloorHalf), (p.Z + SpecularMap.FloorHalf) / (2 * SpecularMap.FloorHalf), 1);
                highlight++;
                if (s > 0.8f) wet++;
                if (s < 0.1f) dry++;
                if (MathF.Abs(mappedAdd - plainAdd * s) > 6 + 0.05f * plainAdd)
                {
                    bad++;
                    if (first == "") first = $"({x},{y}): map {s:F2}, plain adds {plainAdd}, mapped adds {mappedAdd}";
                }
            }
        Assert.That(wet, Is.GreaterThan(30), "the highlight crosses a puddle");
        Assert.That(dry, Is.GreaterThan(30), "and dry tiles");
        Assert.That(bad, Is.LessThan(highlight / 20), $"{bad} of {highlight} highlight pixels are not plain specular × map; first {first}");
    }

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

    static IEnumerable<TestCaseData> SurfaceScenes() =>
        GameApplication.Chapters.C11_AdvancedTopics.SurfaceScenes.All.Select(s => new TestCaseData(s.Id).SetName($"{{m}}({s.Id})"));

    /// <summary>After a frame, what a later frame or scene would trip over is back at GL's defaults.</summary>
    [TestCaseSource(nameof(SurfaceScenes))]
    public void A_frame_leaves_texture_units_blending_and_pixel_store_as_gl_starts(string sceneId)
    {
        var scene = GameApplication.SceneCatalog.Find(sceneId);
        using var context = new OffscreenContext(64, 48);
        var driver = new SceneDriver(scene.Create());
        driver.Start(64, 48);
        driver.Update(SceneDriver.FixedTimestep, new GameFramework.InputFrame());
        driver.Render();
        GLCheck.ThrowIfError(sceneId);
        Assert.Multiple(() =>
        {
            Assert.That(GL.GetInteger(GetPName.ActiveTexture), Is.EqualTo((int)TextureUnit.Texture0), "active texture unit");
            for (int unit = 0; unit < 4; unit++)
            {
                GL.ActiveTexture(TextureUnit.Texture0 + unit);
                Assert.That(GL.IsEnabled(EnableCap.Texture2D), Is.False, $"Texture2D on unit {unit}");
                Assert.That(GL.GetInteger(GetPName.TextureBinding2D), Is.Zero, $"texture bound on unit {unit}");
                GL.GetTexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, out int mode);
                Assert.That(mode, Is.EqualTo((int)TextureEnvMode.Modulate), $"texture environment of unit {unit}");
            }
            GL.ActiveTexture(TextureUnit.Texture0);
            Assert.That(GL.IsEnabled(EnableCap.Blend), Is.False, "blending");
            Assert.That(GL.IsEnabled(EnableCap.PointSprite), Is.False, "point sprites");
            Assert.That(GL.GetBoolean(GetPName.DepthWritemask), Is.True, "depth writes");
            foreach (var p in new[] { GetPName.UnpackRowLength, GetPName.UnpackSkipPixels, GetPName.UnpackSkipRows })
                Assert.That(GL.GetInteger(p), Is.Zero, p.ToString());
        });
        driver.Stop();
    }
}
