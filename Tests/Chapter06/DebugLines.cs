using GameFramework.Imaging;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>
/// The debug lines of Dynamic Lights and Independently Lit Objects (no tests here): from world (4, 4, 0), one unit
/// along the direction each light travels, seen by the still orbit camera of angle 0. A light at angle a on its circle
/// (the orbit camera's formula) sits at red (0, -sin a, -cos a) or green (-sin a, 0, -cos a), so its line runs along
/// red (0, sin a, cos a) or green (sin a, 0, cos a).
/// </summary>
public static class DebugLines
{
    static readonly V3 Origin = new(4, 4, 0);

    /// <summary>Each line is long on screen, the two point different ways, and each line's middle has its colour.</summary>
    public static void AssertReadable(RgbaImage image, double redAngleY, double greenAngleX)
    {
        var camera = OracleCamera.Orbit(0, image.Width, image.Height);
        double ry = redAngleY * Math.PI / 180, gx = greenAngleX * Math.PI / 180;
        (V3 Direction, (int R, int G, int B) Colour, string What)[] lines =
        [
            (new V3(0, Math.Sin(ry), Math.Cos(ry)), (255, 0, 0), $"red, {redAngleY}° round its vertical circle"),
            (new V3(Math.Sin(gx), 0, Math.Cos(gx)), (0, 255, 0), $"green, {greenAngleX}° round its horizontal circle"),
        ];
        var (x0, y0) = camera.ToPixel(Origin);
        var onScreen = new List<(double X, double Y)>();
        foreach (var (direction, colour, what) in lines)
        {
            var (x1, y1) = camera.ToPixel(Origin + direction);
            double length = Math.Sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0));
            Assert.That(length, Is.GreaterThan(image.Width * 0.03), $"{what}: long on screen");
            onScreen.Add(((x1 - x0) / length, (y1 - y0) / length));
            var (mx, my) = Pixel(camera, Origin + direction * 0.5);
            bool found = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    found |= image[mx + dx, my + dy] is var p && (p.R, p.G, p.B) == colour;
            Assert.That(found, Is.True, $"{what}: the line's middle near ({mx},{my})");
        }
        double cos = onScreen[0].X * onScreen[1].X + onScreen[0].Y * onScreen[1].Y;
        Assert.That(cos, Is.LessThan(Math.Cos(30 * Math.PI / 180)), "the two lines point at least 30° apart on screen");
    }
}
