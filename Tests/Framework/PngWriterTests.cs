using GameFramework.Imaging;
using GameHosting.Imaging;
using Tests.Support;

namespace Tests.Framework;

/// <summary>
/// <see cref="PngWriter"/> read back by another decoder (StbImageSharp, through <see cref="Png.Decode"/>): every colour
/// type it writes, every filter on its own and the adaptive choice, both compression levels, sizes that leave a
/// scalar tail after the vector part of each row, and the goldens themselves re-encoded.
/// </summary>
public class PngWriterTests
{
    static readonly (int W, int H)[] Sizes = [(1, 1), (2, 3), (3, 5), (7, 3), (17, 1), (1, 17), (33, 9), (801, 7)];

    /// <summary>Gradients, flat areas and noise, so that each filter wins on some rows and loses on others.</summary>
    static RgbaImage Picture(int w, int h, bool opaque, int seed)
    {
        var random = new Random(seed);
        var image = new RgbaImage(w, h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
            {
                byte noise = (byte)random.Next(256);
                image[x, y] = (y % 3) switch
                {
                    0 => ((byte)(x * 7), (byte)(y * 5), (byte)(x + y), opaque ? (byte)255 : (byte)(x * 3)),
                    1 => (200, 10, noise, opaque ? (byte)255 : noise),
                    _ => (noise, (byte)(255 - noise), (byte)(x * y), opaque ? (byte)255 : (byte)(255 - x)),
                };
            }
        return image;
    }

    static byte ColourType(byte[] png) => png[8 + 8 + 9]; // signature, IHDR length and type, width, height, bit depth

    [Test]
    public void EveryFilterLevelAndSizeDecodesToTheSamePixels(
        [Values(0, 1, 2, 3, 4, 255)] int filterNumber, [Values(1, 6)] int level, [Values(true, false)] bool opaque)
    {
        var filter = (PngWriter.Filter)filterNumber; // None, Sub, Up, Average, Paeth, Adaptive
        foreach (var (w, h) in Sizes)
        {
            var image = Picture(w, h, opaque, seed: w * 100 + h);
            var png = PngWriter.Encode(image, level, filter);
            Assert.That(ColourType(png), Is.EqualTo(opaque ? 2 : 6), $"{w}x{h}: colour type (2 = RGB, 6 = RGBA)");
            Assert.That(Png.Decode(png, "written.png").SameAs(image), Is.True, $"{w}x{h}, filter {filter}, level {level}, opaque {opaque}");
        }
    }

    [Test]
    public void RandomBytesSurviveInBothColourTypes()
    {
        var random = new Random(25);
        foreach (var (w, h) in Sizes)
        {
            var image = new RgbaImage(w, h);
            random.NextBytes(image.Pixels);
            if (w * h > 1) image.Pixels[3] = 254; // at least one pixel that is not opaque
            Assert.That(Png.Decode(PngWriter.Encode(image), "random.png").SameAs(image), Is.True, $"{w}x{h} RGBA");
            var rgb = PngWriter.Encode(image, 6, PngWriter.Filter.Adaptive, rgb: true);
            for (int i = 3; i < image.Pixels.Length; i += 4) image.Pixels[i] = 255;
            Assert.That(Png.Decode(rgb, "random.png").SameAs(image), Is.True, $"{w}x{h} RGB");
        }
    }

    [Test]
    public void TheAdaptiveFilterPicksDifferentFiltersAndBeatsNoFilter()
    {
        var image = Picture(801, 60, opaque: true, seed: 1);
        var adaptive = PngWriter.Encode(image, 6, PngWriter.Filter.Adaptive);
        var none = PngWriter.Encode(image, 6, PngWriter.Filter.None);
        Assert.That(adaptive, Has.Length.LessThan(none.Length));
        Assert.That(adaptive, Is.Not.EqualTo(PngWriter.Encode(image, 6, PngWriter.Filter.Paeth)));
        Assert.That(adaptive, Is.Not.EqualTo(PngWriter.Encode(image, 6, PngWriter.Filter.Sub)));
    }

    /// <summary>Goldens re-encoded (as `render --compression small` would bless them, and at the fast level of
    /// renders and reports) decode to exactly the pixels of the stored golden.</summary>
    [Test]
    public void GoldensReEncodedDecodeEqual([Values(PngCompression.Fast, PngCompression.Small)] PngCompression compression)
    {
        var goldens = Directory.GetFiles(GoldenComparer.GoldenRoot, "*.png", SearchOption.AllDirectories).Order(StringComparer.Ordinal).ToArray();
        Assert.That(goldens, Has.Length.GreaterThan(200));
        // Every 10th golden keeps the test short; the benchmark (`Benchmarks -- png`) checks all of them.
        for (int i = 0; i < goldens.Length; i += 10)
        {
            var golden = Png.Read(goldens[i]);
            Assert.That(Png.Decode(PngWriter.Encode(golden, compression), goldens[i]).SameAs(golden), Is.True, goldens[i]);
        }
    }
}
