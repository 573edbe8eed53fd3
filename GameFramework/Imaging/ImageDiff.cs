namespace GameFramework.Imaging;

/// <summary>How two images differ.</summary>
public sealed record DiffResult(
    int DifferingPixels, int TotalPixels, int WorstDelta, int WorstX, int WorstY, RgbaImage? DiffImage, string? SizeMismatch)
{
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

    public static DiffResult Compare(RgbaImage expected, RgbaImage actual, int channelTolerance = DefaultChannelTolerance)
    {
        if (expected.Width != actual.Width || expected.Height != actual.Height)
            return new DiffResult(expected.Width * expected.Height, expected.Width * expected.Height, 255, 0, 0, null,
                $"size differs: expected {expected.Width}x{expected.Height}, got {actual.Width}x{actual.Height}");

        var diff = new RgbaImage(expected.Width, expected.Height);
        byte[] e = expected.Pixels, a = actual.Pixels, d = diff.Pixels;
        int differing = 0, worst = 0, worstIndex = 0;
        for (int i = 0; i < e.Length; i += 4)
        {
            int delta = 0;
            for (int c = 0; c < 4; c++) delta = Math.Max(delta, Math.Abs(e[i + c] - a[i + c]));
            if (delta > worst) { worst = delta; worstIndex = i / 4; }
            if (delta > channelTolerance)
            {
                differing++;
                (d[i], d[i + 1], d[i + 2]) = ((byte)255, (byte)0, (byte)255); // magenta marks a difference
            }
            else
            {
                // A dimmed, grey copy of the expected image shows where the differences are.
                byte grey = (byte)((e[i] * 30 + e[i + 1] * 59 + e[i + 2] * 11) / 100 / 3);
                d[i] = d[i + 1] = d[i + 2] = grey;
            }
            d[i + 3] = 255;
        }
        return new DiffResult(differing, expected.Width * expected.Height, worst, worstIndex % expected.Width, worstIndex / expected.Width, diff, null);
    }

    public static bool Passes(DiffResult result, double maxFraction = DefaultMaxFraction) =>
        result.SizeMismatch == null && result.Fraction <= maxFraction;
}
