using System.Drawing;
using GameApplication;
using GameApplication.Overlay;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;
using Tests.Support;
using GameHosting.Imaging;

namespace Tests.Window;

/// <summary>The help overlay draws the font's pixels and leaves the scene's GL state exactly as it found it.</summary>
public class OverlayTests
{
    const int W = 800, H = 600;

    static IReadOnlyList<OverlayLine> HelpFor(SceneInfo scene, int frame, OverlayText overlay) =>
        HelpScreen.Lines(scene, "1/2", new HostStatus(frame, 60, Paused: true, SlowMotion: true), GameApplication.WindowExtras.HostControls.KeyTable, overlay.Columns(W));

    // Scenes that leave much state on: textures and blending (UI, houses), lights, fog, particles, split viewports,
    // a culling exercise, vertex buffers.
    [TestCase("textured-planes-ui", 5)]
    [TestCase("textured-planes-8-sorted", 3)]
    [TestCase("lighting-scene", 30)]
    [TestCase("fog-exp2", 2)]
    [TestCase("snow", 60)]
    [TestCase("viewport", 1)]
    [TestCase("culling", 30)]
    [TestCase("vbo-cube", 10)]
    [TestCase("lines-stipple-kept", 1)]
    public void OverlayOnThenOffLeavesTheNextFrameUnchanged(string sceneId, int frame)
    {
        var scene = SceneCatalog.Find(sceneId);
        var clean = OffscreenHost.Render(scene.Create, [frame, frame + 1], W, H, scene.Script);
        var script = scene.Script ?? InputScript.None;

        using var context = new OffscreenContext(W, H);
        using var overlay = new OverlayText();
        var loop = new FixedStepLoop(new SceneDriver(scene.Create()));
        loop.Driver.Start(W, H);
        while (loop.Frame < frame) loop.Step(script.FrameAt(loop.Frame + 1));
        loop.Driver.Render();
        var before = GLState.Snapshot();
        overlay.Draw(HelpFor(scene, frame, overlay), W, H);
        GLCheck.ThrowIfError("drawing the overlay");
        var withOverlay = context.ReadPixels();
        string shot = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"overlay-{sceneId}.png");
        PngWriter.Write(shot, withOverlay);
        TestContext.AddTestAttachment(shot, "the help overlay over the scene");
        var after = GLState.Snapshot();
        loop.Step(script.FrameAt(loop.Frame + 1));
        loop.Driver.Render(); // overlay off
        GLCheck.ThrowIfError($"rendering frame {frame + 1} after the overlay");
        var next = context.ReadPixels();
        loop.Driver.Stop();

        Assert.Multiple(() =>
        {
            Assert.That(after, Is.EqualTo(before), "GL state the overlay changed");
            Assert.That(ImageDiff.Compare(clean[0].Image, withOverlay).DifferingPixels, Is.GreaterThan(W * H / 20),
                "the overlay was drawn over the frame");
            Assert.That(next.Pixels, Is.EqualTo(clean[1].Image.Pixels),
                $"frame {frame + 1} after an overlay differs from the clean frame: {ImageDiff.Compare(clean[1].Image, next).Describe()}");
        });
    }

    [Test]
    public void TextIsTheFontsGlyphsTexelForTexel()
    {
        const string text = "Ag1.7xpqjy9";
        using var context = new OffscreenContext(200, 60);
        using var overlay = new OverlayText { Scale = 2 };
        var driver = new SceneDriver(new Game0());
        driver.Start(200, 60);
        driver.Render();
        var plain = context.ReadPixels();
        overlay.Draw([new OverlayLine(text, Color.White)], 200, 60);
        GLCheck.ThrowIfError("overlay");
        var image = context.ReadPixels();
        driver.Stop();

        int s = overlay.Scale, x0 = 2 * overlay.Margin, y0 = 2 * overlay.Margin;
        int lit = 0;
        for (int i = 0; i < text.Length; i++)
        {
            var glyph = AssetGen.Font.Glyph(text[i]);
            for (int row = 0; row < OverlayText.LineHeight; row++)
                for (int col = 0; col < OverlayText.CharWidth; col++)
                {
                    bool on = row < AssetGen.Font.Rows && col < 5 && glyph[row][col] == '#';
                    for (int dy = 0; dy < s; dy++)
                        for (int dx = 0; dx < s; dx++)
                        {
                            int x = x0 + (i * 6 + col) * s + dx, y = y0 + row * s + dy;
                            var p = image[x, y];
                            if (on) { Assert.That(p, Is.EqualTo((255, 255, 255, 255)), $"'{text[i]}' texel ({col},{row}) at pixel ({x},{y})"); lit++; }
                            else Assert.That(p.R, Is.LessThan(plain[x, y].R), $"panel behind '{text[i]}' at ({x},{y}) is darker than the clear");
                        }
                }
        }
        Assert.That(lit, Is.GreaterThan(50 * s * s), "text pixels lit");
    }

    [Test]
    public void LowercaseDescendersReachBelowTheBaselineAndCapitalsAndDigitsAreAsBefore()
    {
        foreach (char c in "gjpqy")
        {
            var glyph = AssetGen.Font.Glyph(c);
            Assert.That(glyph[AssetGen.Font.Baseline..].Any(r => r.Contains('#')), Is.True, $"'{c}' has a descender");
        }
        Assert.That(AssetGen.Font.Glyph('g'), Is.Not.EqualTo(AssetGen.Font.Glyph('9')), "'g' is not '9'");
        Assert.That(AssetGen.Font.Glyph('g')[0..2], Is.All.EqualTo("....."), "'g' starts at the x-height, '9' at the cap height");
        const string fixedCharacters = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
        foreach (char c in fixedCharacters + "aehx.,")
            Assert.That(AssetGen.Font.Glyph(c)[AssetGen.Font.Baseline..], Is.All.EqualTo("....."), $"'{c}' stays above the baseline");
        // Labels drawn with the font's capitals and digits must not change: the SHA-256 of their 7 rows as they were
        // before the descenders came.
        string rows = string.Join("\n", fixedCharacters.Select(c => string.Concat(AssetGen.Font.Glyph(c)[..AssetGen.Font.Baseline])));
        Assert.That(Convert.ToHexStringLower(System.Security.Cryptography.SHA256.HashData(System.Text.Encoding.ASCII.GetBytes(rows))),
            Is.EqualTo("a9e4237f4b718274cecda814c198a8bca72f27f34a360726520272197781f0b9"), "the capitals and digits");
    }

    [Test]
    public void OverlayFontLayoutIsTheGeneratorsFont()
    {
        Assert.That(AssetGen.Font.SheetCharacters, Is.EqualTo(OverlayText.Characters));
        var sheet = Png.Read(Path.Combine(TestContext.CurrentContext.TestDirectory, "Assets", "font.png"));
        Assert.That((sheet.Width, sheet.Height), Is.EqualTo((128, 128)));
    }

    [Test]
    public void EveryCatalogueTextIsInTheFont()
    {
        var missing = SceneCatalog.All.SelectMany(s => (s.Section + s.SectionTitle + s.Title + s.Teaches + s.Keys).ToCharArray())
            .Concat(GameApplication.WindowExtras.HostControls.KeyTable.SelectMany(k => k.Keys + k.Does))
            .Where(c => OverlayText.CellOf(c) == OverlayText.CellOf('?') && c != '?').Distinct().ToArray();
        Assert.That(missing, Is.Empty, "characters the overlay would show as '?'");
    }

    sealed class Game0 : Game;

    /// <summary>The state the overlay touches, read back with glGet.</summary>
    static class GLState
    {
        public static List<string> Snapshot()
        {
            var state = new List<string>();
            foreach (var cap in new[] { EnableCap.Lighting, EnableCap.DepthTest, EnableCap.CullFace, EnableCap.Fog, EnableCap.Blend,
                         EnableCap.AlphaTest, EnableCap.Texture2D, EnableCap.StencilTest, EnableCap.ScissorTest, EnableCap.ColorMaterial,
                         EnableCap.LineStipple, EnableCap.PolygonStipple, EnableCap.TextureGenS, EnableCap.ClipPlane0, EnableCap.Light0 })
                state.Add($"{cap}={GL.IsEnabled(cap)}");
            foreach (var name in new[] { GetPName.MatrixMode, GetPName.ActiveTexture, GetPName.TextureBinding2D, GetPName.BlendSrc,
                         GetPName.BlendDst, GetPName.AlphaTestFunc, GetPName.ShadeModel, GetPName.ModelviewStackDepth,
                         GetPName.ProjectionStackDepth, GetPName.TextureStackDepth, GetPName.AttribStackDepth, GetPName.ClientAttribStackDepth,
                         GetPName.ArrayBufferBinding, GetPName.UnpackAlignment })
                state.Add($"{name}={GL.GetInteger(name)}");
            foreach (var name in new[] { GetPName.Viewport, GetPName.PolygonMode })
            {
                var v = new int[4];
                GL.GetInteger(name, v);
                state.Add($"{name}={string.Join(",", v)}");
            }
            foreach (var name in new[] { GetPName.CurrentColor, GetPName.ModelviewMatrix, GetPName.ProjectionMatrix, GetPName.TextureMatrix, GetPName.CurrentTextureCoords })
            {
                var v = new float[16];
                GL.GetFloat(name, v);
                state.Add($"{name}={string.Join(",", v.Select(f => f.ToString("R", System.Globalization.CultureInfo.InvariantCulture)))}");
            }
            state.Add($"TextureEnvMode={GetTexEnv()}");
            return state;
        }

        static int GetTexEnv()
        {
            GL.GetTexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, out int mode);
            return mode;
        }
    }
}
