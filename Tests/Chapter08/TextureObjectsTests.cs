using GameApplication.Chapters.C08_TextureMapping;
using GameFramework;
using Tests.Support;
using static Tests.Chapter08.PlanesProbe;

namespace Tests.Chapter08;

/// <summary>1.8.3–1.8.7: texture objects loaded by LoadGLTexture, bound, modulated, unbound.</summary>
[TestOf(typeof(TextureObjects))]
public sealed class TextureObjectsTests
{
    [Test]
    public void TextureObjectsBindModulateAndUnbind()
    {
        var image = TestRender.Frame("texture-objects", 0);
        float size = Math.Min(400 / 4.5f, 300 * 0.6f), gap = (400 - 4 * size) / 5, top = (300 - size) / 2;
        int Center(int i) => (int)(gap * (i + 1) + size * i + size / 2);
        int y = (int)(top + size * 0.8f); // the cab row, v = 0.8
        var texel = Taxi[128, (int)(0.8f * 256)];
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
}
