using GameApplication.Chapters.C08_TextureMapping;
using Tests.Support;
using static Tests.Chapter08.PlanesProbe;

namespace Tests.Chapter08;

/// <summary>1.8.11: the four wrap modes on UVs from -2 to 2.</summary>
[TestOf(typeof(WrapModes))]
public sealed class WrapModesTests
{
    [Test]
    public void WrapModesDifferOutsideZeroToOneAndAgreeInside()
    {
        var image = TestRender.Frame("texture-wrap-modes", 0);
        var taxi = Taxi;
        (int, int) At(int panel, float fx, float fy)
        {
            var (left, top, size) = WrapModes.Panel(panel, 400, 300);
            return ((int)(left + fx * size), (int)(top + fy * size));
        }
        // Fraction 0.625 is UV 0.5: the middle of the picture in every mode.
        var middle = taxi[128, 128];
        for (int i = 0; i < 4; i++)
        {
            var (x, y) = At(i, 0.625f, 0.625f);
            Pixels.AssertColor(image, x, y, (middle.R, middle.G, middle.B), 30, $"panel {i} at UV (0.5, 0.5)");
        }
        var (bx, by) = At(3, 0.03f, 0.03f);
        Pixels.AssertColor(image, bx, by, (255, 128, 0), 1, "ClampToBorder: the border colour outside 0..1");
        var corner = taxi[0, 0];
        var (ex, ey) = At(2, 0.03f, 0.03f);
        Pixels.AssertColor(image, ex, ey, (corner.R, corner.G, corner.B), 2, "ClampToEdge: the top-left texel smeared");
        // Left of the middle, at UV (-0.1, 0.15): Repeat shows u = 0.9 (a white fare box), MirroredRepeat
        // mirrors the tile and shows u = 0.1 (blue sky).
        var (rx, ry) = At(0, 0.475f, 0.5375f);
        var (mx, my) = At(1, 0.475f, 0.5375f);
        var repeat = image[rx, ry];
        var mirrored = image[mx, my];
        var t90 = taxi[230, 38];
        var t10 = taxi[25, 38];
        Pixels.AssertColor(image, rx, ry, (t90.R, t90.G, t90.B), 40, "Repeat at u = -0.1");
        Pixels.AssertColor(image, mx, my, (t10.R, t10.G, t10.B), 40, "MirroredRepeat at u = -0.1");
        Assert.That(repeat, Is.Not.EqualTo(mirrored));
    }
}
