using GameApplication.Chapters.C11_AdvancedTopics;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter11;

/// <summary>1.11.7 Outlines: back faces drawn as thick black lines ring the whole head.</summary>
[TestOf(typeof(Outlines))]
public sealed class OutlinesTests
{
    internal static bool Black(RgbaImage image, int x, int y)
    {
        var (r, g, b, _) = image[x, y];
        return Math.Max(r, Math.Max(g, b)) < 60;
    }

    /// <summary>Background pixels within 2 pixels of the head, as the head draws without an outline.</summary>
    static List<(int X, int Y)> Ring(RgbaImage plain)
    {
        bool Head(int x, int y) => x >= 0 && y >= 0 && x < plain.Width && y < plain.Height && plain[x, y] != (95, 158, 160, 255);
        var ring = new List<(int, int)>();
        for (int y = 0; y < plain.Height; y++)
            for (int x = 0; x < plain.Width; x++)
            {
                if (Head(x, y)) continue;
                bool near = false;
                for (int dy = -2; dy <= 2 && !near; dy++)
                    for (int dx = -2; dx <= 2 && !near; dx++) near = Head(x + dx, y + dy);
                if (near) ring.Add((x, y));
            }
        return ring;
    }

    [TestCase(0)]
    [TestCase(90)]
    public void BackFaceLinesBlackenTheWholeRingAroundTheHead(int frame)
    {
        var plain = TestRender.Frame(() => new Outlines(OutlineMethod.None), frame);
        var ring = Ring(plain);
        Assert.That(ring, Has.Count.GreaterThan(200));
        var outlined = TestRender.Frame("outline-right", frame);
        int black = ring.Count(p => Black(outlined, p.X, p.Y));
        // The scaled hack leaves 12 % of the ring uncovered at frame 90 (tried), the lines under 5 %.
        Assert.That(black, Is.GreaterThan(ring.Count * 93 / 100), $"{black} of {ring.Count} ring pixels are black");
    }
}
