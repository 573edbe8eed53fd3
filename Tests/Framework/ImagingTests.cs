using GameFramework;
using GameFramework.Imaging;
using GameHosting.Imaging;

namespace Tests.Framework;

public class ImagingTests
{
    static RgbaImage Solid(int w, int h, byte r, byte g, byte b)
    {
        var image = new RgbaImage(w, h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) image[x, y] = (r, g, b, 255);
        return image;
    }

    [Test]
    public void PngRoundTripKeepsEveryByte()
    {
        var image = new RgbaImage(3, 2);
        image[0, 0] = (255, 0, 0, 255); image[2, 1] = (1, 2, 3, 4); image[1, 0] = (10, 20, 30, 128);
        var back = Png.Decode(PngWriter.Encode(image), "memory");
        Assert.That(back.SameAs(image), Is.True);
    }

    [Test]
    public void FromBottomUpFlipsRows()
    {
        // GL's first row is the bottom one.
        byte[] bottomUp = [1, 1, 1, 1, 2, 2, 2, 2];
        var image = RgbaImage.FromBottomUp(1, 2, bottomUp);
        Assert.That(image[0, 0], Is.EqualTo(((byte)2, (byte)2, (byte)2, (byte)2)));
    }

    [Test]
    public void DiffCountsOnlyPixelsBeyondTolerance()
    {
        var expected = Solid(10, 10, 100, 100, 100);
        var actual = Solid(10, 10, 101, 100, 100);
        actual[3, 7] = (200, 100, 100, 255);
        var result = ImageDiff.Compare(expected, actual, channelTolerance: 2);
        Assert.Multiple(() =>
        {
            Assert.That(result.DifferingPixels, Is.EqualTo(1));
            Assert.That(result.WorstDelta, Is.EqualTo(100));
            Assert.That((result.WorstX, result.WorstY), Is.EqualTo((3, 7)));
            Assert.That(result.Fraction, Is.EqualTo(0.01).Within(1e-12));
            Assert.That(result.DiffImage![3, 7], Is.EqualTo(((byte)255, (byte)0, (byte)255, (byte)255)), "differences are magenta");
            Assert.That(result.DiffImage![0, 0].R, Is.LessThan(100), "the rest is a dimmed copy");
            Assert.That(ImageDiff.Passes(result, maxFraction: 0.01), Is.True);
            Assert.That(ImageDiff.Passes(result, maxFraction: 0.005), Is.False);
        });
    }

    [Test]
    public void DiffOfDifferentSizesFails()
    {
        var result = ImageDiff.Compare(Solid(4, 4, 0, 0, 0), Solid(4, 5, 0, 0, 0));
        Assert.Multiple(() =>
        {
            Assert.That(ImageDiff.Passes(result, 1.0), Is.False);
            Assert.That(result.Describe(), Does.Contain("4x4").And.Contain("4x5"));
        });
    }

    [Test]
    public void MissingAndCorruptPngNameTheFile()
    {
        string dir = Path.Combine(TestContext.CurrentContext.WorkDirectory, "imaging");
        Directory.CreateDirectory(dir);
        string missing = Path.Combine(dir, "missing.png");
        string corrupt = Path.Combine(dir, "corrupt.png");
        File.WriteAllBytes(corrupt, [0x89, (byte)'P', (byte)'N', (byte)'G', 1, 2, 3]);
        Assert.Multiple(() =>
        {
            Assert.That(() => Png.Read(missing), Throws.TypeOf<FileNotFoundException>().With.Message.Contains("missing.png"));
            Assert.That(() => Png.Read(corrupt), Throws.TypeOf<InvalidDataException>().With.Message.Contains("corrupt.png"));
        });
    }
}
