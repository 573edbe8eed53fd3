using GameFramework.Imaging;
using GameHosting.Imaging;

namespace Tests.Support;

/// <summary>
/// What a student can see: two pictures differ visibly where a channel differs by at least <see cref="Levels"/>
/// levels of 255 (about 6 %, a step the eye sees on a flat area); the golden tolerance's 2 levels is rounding no one sees.
/// </summary>
public static class Visible
{
    public const int Levels = 16;

    /// <summary>The pixels whose largest channel difference is at least <see cref="Levels"/>.</summary>
    public static DiffResult Compare(RgbaImage a, RgbaImage b) => ImageDiff.Compare(a, b, Levels - 1);

    /// <summary>
    /// How visibly two pictures differ: the pixels that differ by at least <see cref="Levels"/>, as a share of the
    /// drawn pixels (those not the background in either picture). On a frame filled by the scene that is the share of
    /// the frame; on a sparse one (a grid of lines, one point) it is the share of what is drawn, so a lesson of a few
    /// lines counts as much as a lesson of a whole floor.
    /// </summary>
    public static (int Differing, int Drawn, double Share) Difference(RgbaImage a, RgbaImage b)
    {
        int differing = Compare(a, b).DifferingPixels;
        int drawn = Drawn(a, b, Background(a));
        return (differing, drawn, drawn == 0 ? 0 : differing / (double)drawn);
    }

    /// <summary>The picture's most common colour: the clear colour of a frame that draws little.</summary>
    public static uint Background(RgbaImage image) => Backgrounds.GetValue(image, i => new(CountBackground(i))).Value;

    static readonly System.Runtime.CompilerServices.ConditionalWeakTable<RgbaImage, System.Runtime.CompilerServices.StrongBox<uint>> Backgrounds = [];

    static uint CountBackground(RgbaImage image)
    {
        var counts = new Dictionary<uint, int>();
        var pixels = System.Runtime.InteropServices.MemoryMarshal.Cast<byte, uint>(image.Pixels);
        uint best = 0;
        int bestCount = 0;
        foreach (uint p in pixels)
        {
            ref int n = ref System.Runtime.InteropServices.CollectionsMarshal.GetValueRefOrAddDefault(counts, p, out _);
            if (++n > bestCount) (best, bestCount) = (p, n);
        }
        return best;
    }

    /// <summary>Pixels that differ from <paramref name="background"/> by more than the golden tolerance in either image.</summary>
    public static int Drawn(RgbaImage a, RgbaImage b, uint background, int tolerance = ImageDiff.DefaultChannelTolerance)
    {
        var pa = System.Runtime.InteropServices.MemoryMarshal.Cast<byte, uint>(a.Pixels);
        var pb = System.Runtime.InteropServices.MemoryMarshal.Cast<byte, uint>(b.Pixels);
        int drawn = 0;
        for (int i = 0; i < pa.Length; i++)
            if (Differs(pa[i], background, tolerance) || Differs(pb[i], background, tolerance)) drawn++;
        return drawn;
    }

    static bool Differs(uint p, uint q, int tolerance)
    {
        for (int shift = 0; shift < 32; shift += 8)
            if (Math.Abs((int)((p >> shift) & 0xFF) - (int)((q >> shift) & 0xFF)) > tolerance) return true;
        return false;
    }
}
