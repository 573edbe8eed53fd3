using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>
/// 1.4.8 strips and fans, drawn in line mode, probed where the scene's vertices put each triangle's edges. The strip's
/// vertices v0..v5 zig-zag between y = 0.3 and y = -0.3 from x = -0.9 in steps of 0.15; the fan's centre is (0.45, 0),
/// its rim vertex k at 45k degrees on an ellipse of radii 0.35 and 0.45, the ninth repeating the first.
/// </summary>
[TestOf(typeof(StripsAndFans))]
public sealed class StripsAndFansTests
{
    static (float X, float Y) Strip(int i) => (-0.9f + (i / 2) * 0.3f + (i % 2) * 0.15f, i % 2 == 0 ? 0.3f : -0.3f);

    static (float X, float Y) Rim(int k) =>
        (0.45f + 0.35f * MathF.Cos(k * MathF.PI / 4), 0.45f * MathF.Sin(k * MathF.PI / 4));

    static (float X, float Y) Centre => (0.45f, 0f);

    static (float X, float Y) Between((float X, float Y) a, (float X, float Y) b) => ((a.X + b.X) / 2, (a.Y + b.Y) / 2);

    static (float X, float Y) Centroid((float X, float Y) a, (float X, float Y) b, (float X, float Y) c) =>
        ((a.X + b.X + c.X) / 3, (a.Y + b.Y + c.Y) / 3);

    static void AssertEdge(GameFramework.Imaging.RgbaImage image, (float X, float Y) at, string what)
    {
        var (x, y) = TestRender.NdcToPixel(at.X, at.Y);
        Assert.That(Pixels.AnyNear(image, x, y, 1, Pixels.White), Is.True, $"{what}: white within 1 px of ({x},{y})");
    }

    static void AssertEmpty(GameFramework.Imaging.RgbaImage image, (float X, float Y) at, string what)
    {
        var (x, y) = TestRender.NdcToPixel(at.X, at.Y);
        Pixels.AssertColor(image, x, y, Pixels.CadetBlue, 0, what);
    }

    /// <summary>Each strip vertex after the first two makes a triangle with the two before it: the edges v2-v3, v1-v3 and
    /// v2-v4 belong only to the strip's second and third triangles, which separate Triangles of the same six vertices
    /// (v0-v1-v2 and v3-v4-v5) would not draw.</summary>
    [Test]
    public void TheStripMakesFourTrianglesOfSixVertices()
    {
        var image = TestRender.Frame("strips-and-fans", 0);
        Assert.Multiple(() =>
        {
            for (int i = 0; i + 1 < 6; i++) AssertEdge(image, Between(Strip(i), Strip(i + 1)), $"strip diagonal v{i}-v{i + 1}");
            for (int i = 0; i + 2 < 6; i++) AssertEdge(image, Between(Strip(i), Strip(i + 2)), $"strip side v{i}-v{i + 2}");
            for (int i = 0; i + 2 < 6; i++) AssertEmpty(image, Centroid(Strip(i), Strip(i + 1), Strip(i + 2)), $"inside strip triangle {i + 1}, line mode");
            AssertEmpty(image, Between(Strip(0), Strip(3)), "no edge from v0 to v3");
        });
    }

    /// <summary>Each rim vertex makes a triangle with the centre and the rim vertex before it: a spoke to every rim vertex
    /// and the rim between them, closed by the ninth vertex repeating the first (without it the edge rim 7 - rim 0 is missing).</summary>
    [Test]
    public void TheFanMakesEightTrianglesAroundItsCentre()
    {
        var image = TestRender.Frame("strips-and-fans", 0);
        Assert.Multiple(() =>
        {
            for (int k = 0; k < 8; k++)
            {
                AssertEdge(image, Between(Centre, Rim(k)), $"spoke to rim {k}");
                AssertEdge(image, Between(Rim(k), Rim(k + 1)), $"rim {k} - rim {(k + 1) % 8}");
                AssertEmpty(image, Centroid(Centre, Rim(k), Rim(k + 1)), $"inside fan triangle {k + 1}, line mode");
            }
        });
    }
}
