using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using NUnit.Framework;
using OpenTK.Graphics.OpenGL;
using GameHosting.Imaging;

namespace Tests.Textures;

/// <summary>
/// The book's convention: the file's top-left texel is at <c>TexCoord2(0, 0)</c> (rows uploaded top first,
/// never flipped). A 4x4 texture with four distinct corner texels is drawn on a quad whose (0, 0) corner
/// is put in different places on screen; the texel must follow it.
/// </summary>
[TestFixture]
public sealed class TextureOrientationTests
{
    static readonly (byte, byte, byte) TopLeft = (200, 10, 20), TopRight = (10, 200, 20), BottomLeft = (10, 20, 200), BottomRight = (250, 250, 250);

    string path = "";

    [OneTimeSetUp]
    public void WriteTexture()
    {
        var image = new RgbaImage(4, 4);
        for (int y = 0; y < 4; y++)
            for (int x = 0; x < 4; x++)
                image[x, y] = (128, 128, 128, 255);
        image[0, 0] = (TopLeft.Item1, TopLeft.Item2, TopLeft.Item3, 255);
        image[3, 0] = (TopRight.Item1, TopRight.Item2, TopRight.Item3, 255);
        image[0, 3] = (BottomLeft.Item1, BottomLeft.Item2, BottomLeft.Item3, 255);
        image[3, 3] = (BottomRight.Item1, BottomRight.Item2, BottomRight.Item3, 255);
        path = Path.Combine(Path.GetTempPath(), $"opengl1x-orientation-{Guid.NewGuid():N}.png");
        PngWriter.Write(path, image);
    }

    [OneTimeTearDown]
    public void DeleteTexture() => File.Delete(path);

    /// <summary>Fills the viewport with the texture; <paramref name="uvAtTopLeftOfScreen"/> picks the UV of the screen's top-left corner.</summary>
    sealed class FullScreenQuad(string file, bool flipped) : Game
    {
        readonly TextureManager textures = new();
        int handle = -1;

        public override void Initialize()
        {
            textures.Initialize();
            handle = textures.LoadTexture(file, useNearestFiltering: true);
            GL.Enable(EnableCap.Texture2D);
        }

        public override void Render()
        {
            GL.BindTexture(TextureTarget.Texture2D, textures.GetGLHandle(handle));
            GL.Color3(1f, 1f, 1f);
            float top = flipped ? 1 : 0, bottom = flipped ? 0 : 1;
            GL.Begin(PrimitiveType.Quads);
            GL.TexCoord2(0f, bottom); GL.Vertex2(-1f, -1f);
            GL.TexCoord2(1f, bottom); GL.Vertex2(1f, -1f);
            GL.TexCoord2(1f, top); GL.Vertex2(1f, 1f);
            GL.TexCoord2(0f, top); GL.Vertex2(-1f, 1f);
            GL.End();
            GL.BindTexture(TextureTarget.Texture2D, 0);
        }

        public override void Shutdown()
        {
            textures.UnloadTexture(handle);
            textures.Shutdown();
        }
    }

    static (byte, byte, byte) Rgb(RgbaImage image, int x, int y)
    {
        var p = image[x, y];
        return (p.R, p.G, p.B);
    }

    [Test]
    public void TexCoordZeroZeroIsTheFilesTopLeftTexel()
    {
        // The book's quad: TexCoord2(0,0) at the top-left vertex, (0,1) at the bottom-left.
        var image = OffscreenHost.RenderFrame(() => new FullScreenQuad(path, flipped: false), 0, 40, 40);
        Assert.That(Rgb(image, 2, 2), Is.EqualTo(TopLeft), "screen top-left");
        Assert.That(Rgb(image, 37, 2), Is.EqualTo(TopRight), "screen top-right");
        Assert.That(Rgb(image, 2, 37), Is.EqualTo(BottomLeft), "screen bottom-left");
        Assert.That(Rgb(image, 37, 37), Is.EqualTo(BottomRight), "screen bottom-right");
    }

    [Test]
    public void PuttingTexCoordZeroZeroAtTheBottomMovesTheTopLeftTexelThere()
    {
        var image = OffscreenHost.RenderFrame(() => new FullScreenQuad(path, flipped: true), 0, 40, 40);
        Assert.That(Rgb(image, 2, 37), Is.EqualTo(TopLeft), "TexCoord2(0,0) is now the screen's bottom-left");
        Assert.That(Rgb(image, 2, 2), Is.EqualTo(BottomLeft));
    }
}
