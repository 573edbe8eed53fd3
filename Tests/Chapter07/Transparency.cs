namespace Tests.Chapter07;

/// <summary>The transparency function of 1.7.1 on the CPU, the reference the blended pictures are held to.</summary>
static class Transparency
{
    /// <summary>SrcAlpha, OneMinusSrcAlpha on one channel.</summary>
    public static double Over(double src, double dst, double alpha) => src * alpha + dst * (1 - alpha);

    /// <summary>The same on a colour of 0..255 channels, rounded as the frame buffer stores it.</summary>
    public static (int, int, int) Over((int R, int G, int B) src, (int R, int G, int B) dst, double alpha) =>
        ((int)Math.Round(Over(src.R, dst.R, alpha)), (int)Math.Round(Over(src.G, dst.G, alpha)), (int)Math.Round(Over(src.B, dst.B, alpha)));
}
