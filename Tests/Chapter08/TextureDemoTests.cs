using GameApplication.Chapters.C08_TextureMapping;
using GameFramework.Imaging;
using Math_Implementation;
using Tests.Support;
using GameFramework;

namespace Tests.Chapter08;

/// <summary>Texture objects, filters, mipmaps, wrap modes and sorting, each checked against what it teaches.</summary>
[TestFixture]
public sealed class TextureDemoTests
{
    static RgbaImage Asset(string name) => Png.Read(GameFramework.TextureManager.ResolvePath("Assets/" + name));

    [Test]
    public void TextureObjectsBindModulateAndUnbind()
    {
        var image = TestRender.Frame("texture-objects", 0);
        var taxi = Asset("crazy_taxi.png");
        float size = Math.Min(400 / 4.5f, 300 * 0.6f), gap = (400 - 4 * size) / 5, top = (300 - size) / 2;
        int Center(int i) => (int)(gap * (i + 1) + size * i + size / 2);
        int y = (int)(top + size * 0.8f); // the cab row, v = 0.8
        var texel = taxi[128, (int)(0.8f * 256)];
        Pixels.AssertColor(image, Center(0), y, (texel.R, texel.G, texel.B), 30, "taxi (Nearest)");
        var checker = image[Center(1), (int)(top + size / 16)];
        Assert.That(checker.R == checker.G && checker.G == checker.B, Is.True, "checkerboard is grey-scale");
        var modulated = image[Center(2), y];
        Assert.That(modulated.R == 0 && modulated.G == 0, Is.True, $"Color3(0,0,1) keeps only blue: {modulated}");
        Assert.That((int)modulated.B, Is.EqualTo(texel.B).Within(30));
        Pixels.AssertColor(image, Center(3), (int)(top + size / 2), (255, 153, 26), 1, "texture 0 bound: the vertex colour");
    }

    [Test]
    public void HelperReportsTheUploadedWidth()
    {
        using var context = new GameHosting.OffscreenContext(4, 4);
        int id = TextureLoading.LoadGLTexture("Assets/ui_atlas.png", out int width, out int height, false);
        Assert.That((width, height), Is.EqualTo((512, 512)));
        Assert.That(TextureLoading.GetWidth(id), Is.EqualTo(512));
        OpenTK.Graphics.OpenGL.GL.DeleteTexture(id);
        GameHosting.GLCheck.ThrowIfError("LoadGLTexture");
    }

    static HashSet<(byte, byte, byte)> Colours(RgbaImage image, int x0, int y0, int w, int h)
    {
        var set = new HashSet<(byte, byte, byte)>();
        for (int y = y0; y < y0 + h; y++)
            for (int x = x0; x < x0 + w; x++)
            {
                var p = image[x, y];
                set.Add((p.R, p.G, p.B));
            }
        return set;
    }

    [Test]
    public void NearestMagnificationShowsOnlyTexelColoursAndLinearBlendsThem()
    {
        var image = TestRender.Frame("texture-filters", 0);
        var taxi = Asset("crazy_taxi.png");
        var texels = Colours(taxi, 100, 184, 32, 32);
        float size = Math.Min(400 * 0.42f, 300 * 0.44f);
        int left = (int)(400 / 2f - size - 8) + 2, right = (int)(400 / 2f + 8) + 2, top = (int)(300 / 2f - size - 6) + 2, inner = (int)size - 4;
        var nearest = Colours(image, left, top, inner, inner);
        var linear = Colours(image, right, top, inner, inner);
        Assert.That(nearest.Except(texels), Is.Empty, "Nearest: every pixel is one texel's colour");
        Assert.That(linear.Except(texels).Count(), Is.GreaterThan(50), "Linear: blends between texels");
    }

    /// <summary>The bottom row is minified about 10 texels to a pixel: Nearest shows only texel colours (black and white
    /// moiré); LinearMipmapLinear reads a small level and is an even grey.</summary>
    [Test]
    public void MinifiedNearestAliasesAndMipmappedIsGrey()
    {
        var image = TestRender.Frame("texture-filters", 0);
        float size = Math.Min(400 * 0.42f, 300 * 0.44f), width = (2 * size + 16 - 2 * 8) / 3;
        int left = (int)(400 / 2f - size - 8), top = (int)(300 / 2f + 6) + 2, inner = (int)size - 4;
        var checker = Colours(Asset("checker.png"), 0, 0, 64, 64);
        var nearest = Colours(image, left + 2, top, (int)width - 4, inner);
        Assert.That(nearest.Except(checker), Is.Empty, "Nearest: every pixel is one texel's colour");
        Assert.That(nearest.Count, Is.GreaterThan(1), "Nearest: both colours of the checker");
        var mipmapped = Colours(image, left + (int)(2 * (width + 8)) + 2, top, (int)width - 4, inner);
        int spread = mipmapped.Max(c => c.Item1) - mipmapped.Min(c => c.Item1);
        Assert.That(spread, Is.LessThan(64), $"LinearMipmapLinear: an even grey, but the reds span {spread} levels");
    }

    [Test]
    public void MipmapsCalmTheDistantFloor()
    {
        var image = TestRender.Frame("mipmap-checkerboard", 0);
        // The band of floor between 40 and 120 units away, rows computed for a 200x300 half viewport.
        var view = Matrix4.LookAt(new Vector3(0f, 1.5f, 1f), new Vector3(0f, 0f, -12f), new Vector3(0f, 1f, 0f));
        int rowNear = Projector.ToPixelIndex(new Vector3(0, 0, -40f), view, 200, 300).Y;
        int rowFar = Projector.ToPixelIndex(new Vector3(0, 0, -120f), view, 200, 300).Y;
        Assert.That(rowNear - rowFar, Is.GreaterThan(3), $"band rows {rowFar}..{rowNear}");
        double Spread(int x0)
        {
            var values = new List<double>();
            for (int y = rowFar; y <= rowNear; y++)
                for (int x = x0 + 60; x < x0 + 140; x++) values.Add(image[x, y].R);
            double mean = values.Average();
            return Math.Sqrt(values.Average(v => (v - mean) * (v - mean)));
        }
        double plain = Spread(0), mipmapped = Spread(200);
        TestContext.Out.WriteLine($"rows {rowFar}..{rowNear}: spread without mipmaps {plain:F1}, with {mipmapped:F1}");
        Assert.That(plain, Is.GreaterThan(40), "without mipmaps the far checkerboard is noise");
        Assert.That(mipmapped, Is.LessThan(plain / 3), "with mipmaps it averages towards grey");
    }

    [Test]
    public void WrapModesDifferOutsideZeroToOneAndAgreeInside()
    {
        var image = TestRender.Frame("texture-wrap-modes", 0);
        var taxi = Asset("crazy_taxi.png");
        (int, int) At(int panel, float fx, float fy)
        {
            var (left, top, size) = WrapModes.Panel(panel, 400, 300);
            return ((int)(left + fx * size), (int)(top + fy * size));
        }
        // Fraction 0.625 is UV 0.5: the middle of the picture in every mode.
        var middle = taxi[128, 128];
        for (int i = 0; i < 4; i++)
        {
            var (x, y) = At(i, 0.625f, 0.625f);
            Pixels.AssertColor(image, x, y, (middle.R, middle.G, middle.B), 30, $"panel {i} at UV (0.5, 0.5)");
        }
        var (bx, by) = At(3, 0.03f, 0.03f);
        Pixels.AssertColor(image, bx, by, (255, 128, 0), 1, "ClampToBorder: the border colour outside 0..1");
        var corner = taxi[0, 0];
        var (ex, ey) = At(2, 0.03f, 0.03f);
        Pixels.AssertColor(image, ex, ey, (corner.R, corner.G, corner.B), 2, "ClampToEdge: the top-left texel smeared");
        // Left of the middle, at UV (-0.1, 0.15): Repeat shows u = 0.9 (a white fare box), MirroredRepeat
        // mirrors the tile and shows u = 0.1 (blue sky).
        var (rx, ry) = At(0, 0.475f, 0.5375f);
        var (mx, my) = At(1, 0.475f, 0.5375f);
        var repeat = image[rx, ry];
        var mirrored = image[mx, my];
        var t90 = taxi[230, 38];
        var t10 = taxi[25, 38];
        Pixels.AssertColor(image, rx, ry, (t90.R, t90.G, t90.B), 40, "Repeat at u = -0.1");
        Pixels.AssertColor(image, mx, my, (t10.R, t10.G, t10.B), 40, "MirroredRepeat at u = -0.1");
        Assert.That(repeat, Is.Not.EqualTo(mirrored));
    }
}
