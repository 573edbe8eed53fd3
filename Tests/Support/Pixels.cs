using GameFramework.Imaging;

namespace Tests.Support;

public static class Pixels
{
    public static readonly (int R, int G, int B) CadetBlue = (95, 158, 160);
    public static readonly (int R, int G, int B) White = (255, 255, 255);

    public static void AssertColor(RgbaImage image, int x, int y, (int R, int G, int B) expected, int tolerance = 2, string? message = null)
    {
        var (r, g, b, _) = image[x, y];
        int delta = Math.Max(Math.Abs(r - expected.R), Math.Max(Math.Abs(g - expected.G), Math.Abs(b - expected.B)));
        Assert.That(delta, Is.LessThanOrEqualTo(tolerance),
            $"{message ?? "pixel"} at ({x},{y}): expected {expected}, got ({r}, {g}, {b}) (tolerance {tolerance})");
    }

    /// <summary>True when some pixel within <paramref name="radius"/> of (x,y) has the colour.</summary>
    public static bool AnyNear(RgbaImage image, int x, int y, int radius, (int R, int G, int B) expected, int tolerance = 2)
    {
        for (int dy = -radius; dy <= radius; dy++)
            for (int dx = -radius; dx <= radius; dx++)
            {
                int px = x + dx, py = y + dy;
                if (px < 0 || py < 0 || px >= image.Width || py >= image.Height) continue;
                var (r, g, b, _) = image[px, py];
                if (Math.Abs(r - expected.R) <= tolerance && Math.Abs(g - expected.G) <= tolerance && Math.Abs(b - expected.B) <= tolerance)
                    return true;
            }
        return false;
    }
}
