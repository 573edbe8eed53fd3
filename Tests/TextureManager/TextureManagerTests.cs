using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using NUnit.Framework;
using OpenTK.Graphics.OpenGL;
using GameHosting.Imaging;

namespace Tests.Textures;

/// <summary>Reference counting, slot reuse, warnings and errors of <see cref="TextureManager"/> in a bare GL context.</summary>
[TestFixture]
public sealed class TextureManagerTests
{
    string folder = "";
    OffscreenContext? context;
    StringWriter warnings = new();
    GameFramework.TextureManager manager = new();

    [SetUp]
    public void SetUp()
    {
        folder = Path.Combine(Path.GetTempPath(), "opengl1x-textures-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(folder);
        context = new OffscreenContext(8, 8);
        warnings = new StringWriter();
        manager = new GameFramework.TextureManager(warnings);
        manager.Initialize();
    }

    [TearDown]
    public void TearDown()
    {
        if (manager.IsInitialized) manager.Shutdown();
        context?.Dispose();
        warnings.Dispose();
        Directory.Delete(folder, recursive: true);
    }

    string WritePng(string name, int width, int height)
    {
        var image = new RgbaImage(width, height);
        for (int i = 0; i < image.Pixels.Length; i++) image.Pixels[i] = (byte)(i * 7);
        var path = Path.Combine(folder, name);
        PngWriter.Write(path, image);
        return path;
    }

    [Test]
    public void LoadingTheSamePathTwiceReturnsTheSameHandleWithTwoReferences()
    {
        var path = WritePng("a.png", 4, 4);
        int first = manager.LoadTexture(path);
        int second = manager.LoadTexture(path);
        Assert.That(second, Is.EqualTo(first));
        Assert.That(manager.GetReferenceCount(first), Is.EqualTo(2));
        Assert.That(manager.LoadedCount, Is.EqualTo(1));

        int gl = manager.GetGLHandle(first);
        manager.UnloadTexture(first);
        Assert.That(GL.IsTexture(gl), Is.True, "one reference is still held");
        manager.UnloadTexture(first);
        Assert.That(GL.IsTexture(gl), Is.False, "the last unload deletes the GL texture");
        Assert.That(() => manager.GetTextureWidth(first), Throws.ArgumentException.With.Message.Contains("unloaded"));
        GLCheck.ThrowIfError("reference counting");
    }

    [Test]
    public void RelativeAndAbsoluteSpellingsOfOnePathShareOneTexture()
    {
        var path = WritePng("b.png", 4, 4);
        int absolute = manager.LoadTexture(path);
        int relative = manager.LoadTexture(Path.GetRelativePath(AppContext.BaseDirectory, path));
        Assert.That(relative, Is.EqualTo(absolute));
    }

    [Test]
    public void AnUnloadedSlotIsReusedAndAReloadGetsALiveTexture()
    {
        var a = WritePng("a.png", 4, 4);
        var b = WritePng("b.png", 8, 2);
        int ha = manager.LoadTexture(a);
        int hb = manager.LoadTexture(b);
        manager.UnloadTexture(ha);

        // The book's manager found a's stale entry by path here and returned its deleted GL name.
        int again = manager.LoadTexture(a);
        Assert.That(again, Is.EqualTo(ha), "the freed slot is reused");
        Assert.That(GL.IsTexture(manager.GetGLHandle(again)), Is.True, "a reload is a live texture");
        Assert.That(manager.GetReferenceCount(again), Is.EqualTo(1));
        Assert.That(manager.GetTextureSize(hb), Is.EqualTo(new System.Drawing.Size(8, 2)));
        Assert.That(manager.GetTextureWidth(hb), Is.EqualTo(8));
        Assert.That(manager.GetTextureHeight(hb), Is.EqualTo(2));
    }

    [Test]
    public void ShutdownWarnsAboutHeldReferencesAndDeletesEveryTexture()
    {
        int held = manager.LoadTexture(WritePng("held.png", 4, 4));
        manager.LoadTexture(WritePng("held.png", 4, 4));
        int released = manager.LoadTexture(WritePng("released.png", 4, 4));
        int heldGL = manager.GetGLHandle(held), releasedGL = manager.GetGLHandle(released);
        manager.UnloadTexture(released);

        manager.Shutdown();

        var text = warnings.ToString();
        Assert.That(text, Does.Contain("held.png").And.Contain("2 time(s)"));
        Assert.That(text, Does.Not.Contain("released.png"));
        Assert.That(GL.IsTexture(heldGL), Is.False);
        Assert.That(GL.IsTexture(releasedGL), Is.False);
        Assert.That(manager.IsInitialized, Is.False);
        Assert.That(() => manager.LoadTexture("x.png"), Throws.InvalidOperationException);
        GLCheck.ThrowIfError("shutdown");
    }

    [Test]
    public void ANonPowerOfTwoImageLoadsWithAWarningNamingTheFile()
    {
        int h = manager.LoadTexture(WritePng("npot.png", 6, 4));
        Assert.That(warnings.ToString(), Does.Contain("npot.png").And.Contain("6x4").And.Contain("power of two"));
        Assert.That(manager.GetTextureWidth(h), Is.EqualTo(6));
        GLCheck.ThrowIfError("npot upload");
    }

    [Test]
    public void PowerOfTwoImagesLoadWithoutWarnings()
    {
        manager.LoadTexture(WritePng("pot.png", 16, 4));
        Assert.That(warnings.ToString(), Is.Empty);
    }

    [Test]
    public void ALargeImageLoadsWithAWarning()
    {
        int h = manager.LoadTexture(WritePng("wide.png", 4096, 2));
        Assert.That(warnings.ToString(), Does.Contain("wide.png").And.Contain("larger than 2048"));
        Assert.That(manager.GetTextureWidth(h), Is.EqualTo(4096));
        GLCheck.ThrowIfError("large upload");
    }

    [Test]
    public void AnImageBeyondTheMaximumTextureSizeIsInvalidData()
    {
        GL.GetInteger(GetPName.MaxTextureSize, out int max);
        var path = WritePng("too_wide.png", max + 1, 1);
        Assert.That(() => manager.LoadTexture(path),
            // Refused before any upload, by the PNG reader's size bound or by GL_MAX_TEXTURE_SIZE, whichever is lower.
            Throws.TypeOf<InvalidDataException>().With.Message.Contains("too_wide.png").And.Message.Contains($"{max + 1}x1"));
        Assert.That(manager.LoadedCount, Is.Zero);
        GLCheck.ThrowIfError("refused upload");
    }

    [Test]
    public void AMissingFileIsFileNotFoundNamingIt()
    {
        Assert.That(() => manager.LoadTexture("Assets/no_such_texture.png"),
            Throws.TypeOf<FileNotFoundException>().With.Message.Contains("no_such_texture.png"));
        Assert.That(manager.LoadedCount, Is.Zero);
    }

    [Test]
    public void ACorruptFileIsInvalidDataNamingIt()
    {
        var path = Path.Combine(folder, "corrupt.png");
        File.WriteAllBytes(path, [0x89, (byte)'P', (byte)'N', (byte)'G', 1, 2, 3, 4, 5]);
        Assert.That(() => manager.LoadTexture(path), Throws.TypeOf<InvalidDataException>().With.Message.Contains("corrupt.png"));
        Assert.That(manager.LoadedCount, Is.Zero);
        GLCheck.ThrowIfError("failed load");
    }

    [Test]
    public void MisuseThrows()
    {
        Assert.That(() => manager.LoadTexture(""), Throws.ArgumentException);
        Assert.That(() => manager.UnloadTexture(0), Throws.TypeOf<ArgumentOutOfRangeException>());
        Assert.That(() => manager.GetGLHandle(-1), Throws.TypeOf<ArgumentOutOfRangeException>());
        var uninitialized = new GameFramework.TextureManager(warnings);
        Assert.That(() => uninitialized.Shutdown(), Throws.InvalidOperationException);
    }

    [Test]
    public void InitializingTwiceWarnsAndStartsEmpty()
    {
        manager.LoadTexture(WritePng("a.png", 4, 4));
        manager.Initialize();
        Assert.That(warnings.ToString(), Does.Contain("initialized twice"));
        Assert.That(manager.LoadedCount, Is.Zero);
    }

    [Test]
    public void TexelsAreUploadedAsUnsignedBytesInRgbaOrderAndRgbFilesGetOpaqueAlpha()
    {
        // The taxi is a 24-bit PNG: the upload must expand it to RGBA with alpha 255.
        int taxi = manager.LoadTexture("Assets/crazy_taxi.png");
        var expected = Png.Read(GameFramework.TextureManager.ResolvePath("Assets/crazy_taxi.png"));
        var texels = new byte[256 * 256 * 4];
        GL.BindTexture(TextureTarget.Texture2D, manager.GetGLHandle(taxi));
        GL.GetTexImage(TextureTarget.Texture2D, 0, OpenTK.Graphics.OpenGL.PixelFormat.Rgba, PixelType.UnsignedByte, texels);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        // GetTexImage returns row 0 first, the row uploaded first: the file's top row.
        Assert.That(texels, Is.EqualTo(expected.Pixels));
        Assert.That(texels.Where((_, i) => i % 4 == 3).All(a => a == 255), Is.True);
        GLCheck.ThrowIfError("readback");
    }

    [Test]
    public void MipmapsAreGeneratedWhenAsked()
    {
        int h = manager.LoadTexture("Assets/checker.png", generateMipmaps: true);
        GL.BindTexture(TextureTarget.Texture2D, manager.GetGLHandle(h));
        GL.GetTexLevelParameter(TextureTarget.Texture2D, 6, GetTextureParameter.TextureWidth, out int lastLevel);
        GL.GetTexParameter(TextureTarget.Texture2D, GetTextureParameter.TextureMinFilter, out int min);
        var oneTexel = new byte[4];
        GL.GetTexImage(TextureTarget.Texture2D, 6, OpenTK.Graphics.OpenGL.PixelFormat.Rgba, PixelType.UnsignedByte, oneTexel);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        Assert.That(lastLevel, Is.EqualTo(1), "64x64 has levels 0..6, the last 1x1");
        Assert.That((TextureMinFilter)min, Is.EqualTo(TextureMinFilter.LinearMipmapLinear));
        Assert.That((int)oneTexel[0], Is.EqualTo(128).Within(2), "the 1x1 level averages the checkerboard to grey");
        GLCheck.ThrowIfError("mipmaps");
    }
}
