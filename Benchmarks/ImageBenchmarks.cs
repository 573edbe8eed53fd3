using BenchmarkDotNet.Attributes;
using BenchmarkDotNet.Configs;
using GameFramework.Imaging;
using GameHosting.Imaging;

namespace Benchmarks;

/// <summary>
/// <see cref="ImageDiff.Compare"/> on two 800×600 frames (the golden size) that differ in 0.1 % of their
/// pixels, against the per-pixel loop it replaced (kept here as the baseline); and PNG encode and decode of a
/// rendered-looking frame.
/// </summary>
[GroupBenchmarksBy(BenchmarkLogicalGroupRule.ByCategory), CategoriesColumn]
public class ImageBenchmarks
{
    public const int Width = 800, Height = 600;
    RgbaImage expected = null!, actual = null!;
    byte[] png = null!;

    [GlobalSetup]
    public void Setup()
    {
        var random = new Random(1);
        expected = new RgbaImage(Width, Height);
        // Smooth gradients with flat areas, like a render, so that PNG's filters have the usual work to do.
        for (int y = 0; y < Height; y++)
            for (int x = 0; x < Width; x++)
                expected[x, y] = ((byte)(x * 255 / Width), (byte)(y * 255 / Height), (byte)((x / 40 + y / 40) % 2 * 200), 255);
        actual = new RgbaImage(Width, Height, (byte[])expected.Pixels.Clone());
        for (int i = 0; i < Width * Height / 1000; i++)
            actual[random.Next(Width), random.Next(Height)] = (255, 0, 0, 255);
        png = PngWriter.Encode(expected);
    }

    [Benchmark(Baseline = true), BenchmarkCategory("diff")]
    public int DiffPerPixelLoop() => ScalarCompare(expected.Pixels, actual.Pixels, ImageDiff.DefaultChannelTolerance);

    [Benchmark, BenchmarkCategory("diff")]
    public int DiffCompareSimd() => ImageDiff.Compare(expected, actual).DifferingPixels;

    [Benchmark, BenchmarkCategory("png")]
    public int PngEncode() => PngWriter.Encode(expected).Length;

    [Benchmark, BenchmarkCategory("png")]
    public int PngDecode() => Png.Decode(png, "memory").Width;

    /// <summary>The comparison as it was before vectorising, without the diff image it also built.</summary>
    static int ScalarCompare(byte[] e, byte[] a, int tolerance)
    {
        int differing = 0, worst = 0, worstIndex = 0;
        for (int i = 0; i < e.Length; i += 4)
        {
            int delta = 0;
            for (int c = 0; c < 4; c++) delta = Math.Max(delta, Math.Abs(e[i + c] - a[i + c]));
            if (delta > worst) { worst = delta; worstIndex = i / 4; }
            if (delta > tolerance) differing++;
        }
        return differing + worstIndex;
    }
}
