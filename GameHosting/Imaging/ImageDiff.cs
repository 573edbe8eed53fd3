using System.Numerics;
using System.Runtime.InteropServices;
using GameFramework.Imaging;

namespace GameHosting.Imaging;

/// <summary>How two images differ.</summary>
public sealed record DiffResult(
    int DifferingPixels, int TotalPixels, int WorstDelta, int WorstX, int WorstY, string? SizeMismatch)
{
    Lazy<RgbaImage>? diffImage;

    /// <summary>
    /// A dimmed grey copy of the expected image with every differing pixel magenta; null on a size mismatch.
    /// Built on first use: a frame that passes is never looked at, so it costs no allocation.
    /// </summary>
    public RgbaImage? DiffImage => diffImage?.Value;

    internal DiffResult WithDiffImage(Func<RgbaImage> build)
    {
        diffImage = new Lazy<RgbaImage>(build);
        return this;
    }

    public double Fraction => TotalPixels == 0 ? 1 : DifferingPixels / (double)TotalPixels;

    public string Describe() => SizeMismatch ??
        string.Create(System.Globalization.CultureInfo.InvariantCulture, $"{DifferingPixels} of {TotalPixels} pixels differ ({Fraction * 100:0.000}%); worst channel delta {WorstDelta} at ({WorstX},{WorstY})");
}

/// <summary>
/// Image comparison with a per-channel tolerance and a bound on the fraction of pixels that may exceed it.
/// Identical renders are expected on one Mesa build; the tolerance is for other Mesa versions.
/// </summary>
public static class ImageDiff
{
    public const int DefaultChannelTolerance = 2;
    public const double DefaultMaxFraction = 0.001;

    /// <summary>
    /// Counts the pixels whose largest channel difference exceeds <paramref name="channelTolerance"/> and finds
    /// the first pixel with the largest difference. Every golden check runs this on 800×600 frames, so it works on
    /// whole SIMD registers (<see cref="Vector{T}"/>: 8 pixels per step with AVX2) and the scalar loop only takes
    /// the last few pixels.
    /// </summary>
    public static DiffResult Compare(RgbaImage expected, RgbaImage actual, int channelTolerance = DefaultChannelTolerance)
    {
        if (expected.Width != actual.Width || expected.Height != actual.Height)
            return new DiffResult(expected.Width * expected.Height, expected.Width * expected.Height, 255, 0, 0,
                $"size differs: expected {expected.Width}x{expected.Height}, got {actual.Width}x{actual.Height}");

        var (differing, worst, worstIndex) = Count(expected.Pixels, actual.Pixels, channelTolerance);
        int width = expected.Width;
        return new DiffResult(differing, expected.Width * expected.Height, worst, worstIndex % width, worstIndex / width, null)
            .WithDiffImage(() => DiffImage(expected, actual, channelTolerance));
    }

    static (int Differing, int Worst, int WorstIndex) Count(byte[] expected, byte[] actual, int channelTolerance)
    {
        int differing = 0, worst = 0, worstIndex = 0, pixel = 0;
        int lanes = Vector<int>.Count; // pixels per vector: one 32-bit lane holds one RGBA pixel
        if (Vector.IsHardwareAccelerated && expected.Length >= Vector<byte>.Count)
        {
            var e = MemoryMarshal.Cast<byte, Vector<byte>>(expected);
            var a = MemoryMarshal.Cast<byte, Vector<byte>>(actual);
            var tolerance = new Vector<int>(channelTolerance);
            var lowByte = new Vector<int>(0xFF);
            var over = Vector<int>.Zero; // per lane: minus the number of differing pixels seen in that lane
            var worstSoFar = new Vector<int>(0);
            for (int v = 0; v < e.Length; v++, pixel += lanes)
            {
                // |e − a| per byte without widening: max − min of unsigned bytes.
                var delta = Vector.Max(e[v], a[v]) - Vector.Min(e[v], a[v]);
                // Largest of the 4 channel deltas into the low byte of each 32-bit lane: fold bytes 1 and 3
                // onto 0 and 2 (shift by 8), then 2 onto 0 (shift by 16). The upper bytes become junk; mask them.
                var lane = delta.As<byte, uint>();
                var m = Vector.Max(delta, Vector.ShiftRightLogical(lane, 8).As<uint, byte>()).As<byte, uint>();
                m = Vector.Max(m.As<uint, byte>(), Vector.ShiftRightLogical(m, 16).As<uint, byte>()).As<byte, uint>();
                var pixelDelta = m.As<uint, int>() & lowByte;
                over += Vector.GreaterThan(pixelDelta, tolerance); // true is −1
                if (Vector.GreaterThanAny(pixelDelta, worstSoFar))
                {
                    // Rare (at most 255 times per image): the first lane with this vector's maximum is the first
                    // pixel of the image with the new worst delta, since every earlier pixel was smaller.
                    for (int k = 0; k < lanes; k++)
                        if (pixelDelta[k] > worst) { worst = pixelDelta[k]; worstIndex = pixel + k; }
                    worstSoFar = new Vector<int>(worst);
                }
            }
            differing = -Vector.Sum(over);
        }
        for (int i = pixel * 4; i < expected.Length; i += 4, pixel++)
        {
            int delta = PixelDelta(expected, actual, i);
            if (delta > worst) { worst = delta; worstIndex = pixel; }
            if (delta > channelTolerance) differing++;
        }
        return (differing, worst, worstIndex);
    }

    static int PixelDelta(byte[] e, byte[] a, int i) =>
        Math.Max(Math.Max(Math.Abs(e[i] - a[i]), Math.Abs(e[i + 1] - a[i + 1])),
                 Math.Max(Math.Abs(e[i + 2] - a[i + 2]), Math.Abs(e[i + 3] - a[i + 3])));

    static RgbaImage DiffImage(RgbaImage expected, RgbaImage actual, int channelTolerance)
    {
        var diff = new RgbaImage(expected.Width, expected.Height);
        byte[] e = expected.Pixels, a = actual.Pixels, d = diff.Pixels;
        for (int i = 0; i < e.Length; i += 4)
        {
            if (PixelDelta(e, a, i) > channelTolerance)
                (d[i], d[i + 1], d[i + 2]) = ((byte)255, (byte)0, (byte)255); // magenta marks a difference
            else
            {
                // A dimmed, grey copy of the expected image shows where the differences are.
                byte grey = (byte)((e[i] * 30 + e[i + 1] * 59 + e[i + 2] * 11) / 100 / 3);
                d[i] = d[i + 1] = d[i + 2] = grey;
            }
            d[i + 3] = 255;
        }
        return diff;
    }

    public static bool Passes(DiffResult result, double maxFraction = DefaultMaxFraction) =>
        result.SizeMismatch == null && result.Fraction <= maxFraction;
}
