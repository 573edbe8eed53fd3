using GameApplication.Chapters.C11_AdvancedTopics;
using GameHosting;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using Tests.Support;
using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>1.11 part 1: every surface scene hands GL back as it found it (texture units, blending, pixel store).</summary>
public sealed class SurfaceScenesGLStateTests
{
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
