using GameApplication.Chapters.C11_AdvancedTopics;
using GameFramework.Imaging;
using Tests.Support;
using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>1.11.2 Sub Textures: the cab panel is the cab's rectangle of the picture, and only the TexSubImage2D region changes.</summary>
[TestOf(typeof(SubTextures))]
public sealed class SubTexturesTests
{
    const int W = 400, H = 300;

    [Test]
    public void The_cab_panel_is_the_cabs_rectangle_of_the_picture()
    {
        var image = TestRender.Frame("sub-textures", 0, W, H);
        var taxi = Asset("crazy_taxi.png");
        var (left, top, size) = SubTextures.Panel(1, W, H);
        var cab = SubTextures.Cab;
        int probes = 0, bad = 0;
        for (int y = (int)top + 1; y < top + size - 1; y += 2)
            for (int x = (int)left + 1; x < left + size - 1; x += 2)
            {
                int tx = cab.X + (int)((x + 0.5f - left) / size * cab.W), ty = cab.Y + (int)((y + 0.5f - top) / size * cab.H);
                probes++;
                if (Delta(image[x, y], taxi[tx, ty]) > 0) bad++;
            }
        Assert.That(bad, Is.LessThan(probes / 50), $"{bad} of {probes} pixels are not the cab's texel (Nearest)");
    }

    [Test]
    public void Only_the_TexSubImage2D_region_changes_between_frames()
    {
        var first = TestRender.Frame("sub-textures", 0, W, H);
        var later = TestRender.Frame("sub-textures", 40, W, H);
        var (left, top, size) = SubTextures.Panel(2, W, H);
        var live = SubTextures.Live;
        float k = size / 256f;
        int inside = 0, changedInside = 0, changedOutside = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
            {
                bool changed = Delta(first[x, y], later[x, y]) > 0;
                float tx = (x + 0.5f - left) / k, ty = (y + 0.5f - top) / k;
                bool inRegion = tx >= live.X && tx < live.X + live.W && ty >= live.Y && ty < live.Y + live.H && x >= left && y >= top;
                if (inRegion) { inside++; if (changed) changedInside++; }
                else if (changed) changedOutside++;
            }
        Assert.That(changedInside, Is.GreaterThan(inside / 5), $"{changedInside} of {inside} pixels of the region changed");
        Assert.That(changedOutside, Is.Zero, "pixels outside the region changed");
    }
}
