using GameApplication.Chapters.C08_TextureMapping;
using GameApplication.Chapters.C09_Particles;
using GameFramework;
using GameHosting;
using GameHosting.Imaging;
using GameFramework.Imaging;
using GameFramework.Particles;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter09;

/// <summary>The snow scene's pictures, checked against its own particles projected with our matrices.</summary>
[TestOf(typeof(SnowExample))]
public sealed class SnowExampleTests
{
    static (int X, int Y) PixelOf(Vector3 world)
    {
        var viewProjection = Matrix4.Perspective(60, 4f / 3f, 0.01f, 1000) * TexturedPlanes.View;
        var ndc = Matrix4.MultiplyPoint(viewProjection, world);
        return TestRender.NdcToPixel(ndc.X, ndc.Y);
    }

    [Test]
    public void Flakes_show_white_where_our_matrices_put_them_over_open_sky()
    {
        var empty = TestRender.Frame("snow", 0); // no update yet: no flakes, the world and UI alone
        SnowExample scene = null!;
        var image = TestRender.Frame(() => scene = new SnowExample(), 480);
        int checkedFlakes = 0, white = 0;
        foreach (var p in scene.Snow.LiveParticles)
        {
            // The texel at the middle of the star is opaque white.
            var (x, y) = PixelOf(p.position + new Vector3(p.size / 2, -p.size / 2, 0));
            if (x < 2 || y < 2 || x >= 398 || y >= 298) continue;
            if (!(empty[x, y] is var (r0, g0, b0, _) && (r0, g0, b0) == Pixels.CadetBlue)) continue; // only over open sky
            checkedFlakes++;
            // A 4-pixel flake's opaque middle is under a pixel wide and, without mipmaps, a pixel samples one
            // point of the 128x128 star (possibly between its arms): look at the 3x3 pixels around it and
            // expect most, not all, flakes to show.
            bool isWhite = false;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++)
                    if (image[x + dx, y + dy] is var (r, g, b, _) && r > 200 && g > 200 && b > 200) isWhite = true;
            if (isWhite) white++;
        }
        Assert.That(checkedFlakes, Is.GreaterThan(300), "plenty of flakes in front of the sky");
        Assert.That(white, Is.GreaterThan(checkedFlakes * 0.9), $"{white} of {checkedFlakes} flake centres are white");
    }

    [Test]
    public void The_ui_stays_on_top_of_the_snow()
    {
        var empty = TestRender.Frame("snow", 0);
        var full = TestRender.Frame("snow", 480);
        // Over the health bar (top-left, 10..220 x 10..53, in front of the snow cloud) every clearly
        // opaque UI pixel — far from the sky colour behind it — is the same with and without snow.
        int opaque = 0, changed = 0;
        for (int y = 10; y < 53; y++)
            for (int x = 10; x < 220; x++)
            {
                var (r, g, b, _) = empty[x, y];
                if (Math.Abs(r - 95) + Math.Abs(g - 158) + Math.Abs(b - 160) < 150) continue;
                opaque++;
                if (full[x, y] != empty[x, y]) changed++;
            }
        Assert.That(opaque, Is.GreaterThan(3000));
        // Only the art's soft edges (partly transparent texels) may let some snow through.
        Assert.That(changed, Is.LessThan(opaque / 100), $"{changed} of {opaque} opaque UI pixels changed under the snow");
        var sky = ImageDiff.Compare(Crop(empty, 230, 0, 170, 60), Crop(full, 230, 0, 170, 60), channelTolerance: 0);
        Assert.That(sky.DifferingPixels, Is.GreaterThan(500), "the snow does fall in the sky to the right of the bar");
    }

    static RgbaImage Crop(RgbaImage image, int x0, int y0, int w, int h)
    {
        var result = new RgbaImage(w, h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                result[x, y] = image[x0 + x, y0 + y];
        return result;
    }
}
