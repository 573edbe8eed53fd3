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
}
