using GameFramework.Imaging;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>What the 1.4 scenes drew: every pixel that is not the cleared CadetBlue. No matrices are set in 1.4, so a
/// vertex's pixel is its NDC position (<see cref="TestRender.NdcToPixel"/>).</summary>
static class Drawn
{
    public static bool At(RgbaImage image, int x, int y)
    {
        var (r, g, b, _) = image[x, y];
        return (r, g, b) != Pixels.CadetBlue;
    }

    public static int Count(RgbaImage image)
    {
        int count = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
                if (At(image, x, y)) count++;
        return count;
    }

    /// <summary>The pixels of columns <paramref name="fromX"/> to <paramref name="toX"/> (exclusive) whose red lies more
    /// than 16 levels from both the sky's and white's: edge pixels that blending mixed from partial coverage.</summary>
    static int PartlyCovered(RgbaImage image, int fromX, int toX)
    {
        int count = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = fromX; x < toX; x++)
            {
                var (r, _, _, _) = image[x, y];
                if (r > Pixels.CadetBlue.R + 16 && r < 255 - 16) count++;
            }
        return count;
    }

    /// <summary>The scenes that draw a shape twice, hard-edged on the left and anti-aliased on the right: no partly
    /// covered pixel on the left, more than <paramref name="minimum"/> on the right.</summary>
    public static void AssertSoftEdgesOnlyOnTheRight(RgbaImage image, int minimum, string left, string right)
    {
        Assert.That(PartlyCovered(image, 0, image.Width / 2), Is.Zero, left);
        Assert.That(PartlyCovered(image, image.Width / 2, image.Width), Is.GreaterThan(minimum), right);
    }
}
