using GameApplication.Chapters.C11_AdvancedTopics;
using GameFramework.Imaging;
using Tests.Support;
using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>1.11.3 Billboards: cylindrical and spherical quads keep their screen shape as the camera orbits; a fixed quad does not.</summary>
[TestOf(typeof(Billboards))]
public sealed class BillboardsTests
{
    const int W = 400, H = 300;

    /// <summary>Bounding box (width, height) of a colour and how much of the box it fills.</summary>
    static (int W, int H, double Fill) Shape(RgbaImage image, (int R, int G, int B) colour)
    {
        int minX = int.MaxValue, minY = int.MaxValue, maxX = -1, maxY = -1, count = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
            {
                var p = image[x, y];
                if (p.R != colour.R || p.G != colour.G || p.B != colour.B) continue;
                count++;
                (minX, maxX, minY, maxY) = (Math.Min(minX, x), Math.Max(maxX, x), Math.Min(minY, y), Math.Max(maxY, y));
            }
        Assert.That(count, Is.GreaterThan(100), $"colour {colour} is on screen");
        int w = maxX - minX + 1, h = maxY - minY + 1;
        return (w, h, count / (double)(w * h));
    }

    [Test]
    public void Billboards_keep_their_screen_shape_as_the_camera_orbits_and_a_fixed_quad_does_not()
    {
        var frames = new[] { 0, 90, 180 }.Select(f => TestRender.Frame(() => new Billboards(probe: true), f, W, H)).ToList();
        var spherical = frames.Select(f => Shape(f, (255, 255, 0))).ToList();
        var cylindrical = frames.Select(f => Shape(f, (255, 0, 0))).ToList();
        var fixedQuad = frames.Select(f => Shape(f, (0, 0, 255))).ToList();
        double Ratio(IEnumerable<(int W, int H, double Fill)> shapes) =>
            shapes.Max(s => s.H / (double)s.W) / shapes.Min(s => s.H / (double)s.W);
        Assert.Multiple(() =>
        {
            foreach (var s in spherical)
            {
                Assert.That(s.Fill, Is.GreaterThan(0.95), $"the spherical billboard is a screen-aligned rectangle (a cylindrical one seen from above is a trapezoid, under 90 %): fills {s.Fill:P1} of its box");
                Assert.That(s.H / (double)s.W, Is.EqualTo(1.0).Within(0.04), "and a square quad stays square on screen");
            }
            Assert.That(Ratio(cylindrical), Is.LessThan(1.12), $"the cylindrical billboard keeps its shape (within perspective): {string.Join(", ", cylindrical)}");
            Assert.That(Ratio(fixedQuad), Is.GreaterThan(1.4), $"the fixed quad's shape changes as it is seen from the side: {string.Join(", ", fixedQuad)}");
        });
    }
}
