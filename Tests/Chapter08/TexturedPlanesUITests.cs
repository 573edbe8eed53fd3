using GameApplication.Chapters.C08_TextureMapping;
using Tests.Support;
using static Tests.Chapter08.PlanesProbe;

namespace Tests.Chapter08;

/// <summary>1.8.12.1: the UI in a pixel-perfect orthographic pass over the world.</summary>
[TestOf(typeof(TexturedPlanesUI))]
public sealed class TexturedPlanesUITests
{
    [Test]
    public void UiButtonsArePixelExactAtNativeSizeAndFollowTheWindow()
    {
        foreach (var (width, height) in new[] { (400, 300), (800, 600) })
        {
            var image = TestRender.Frame(() => new TexturedPlanesUI(), 0, width, height);
            int top = height - 10 - 92;
            var buttons = new[] { (Left: width - 10 - 92 - 10 - 92 - 10 - 92, X: 16, Y: 104), (Left: width - 10 - 92 - 10 - 92, X: 120, Y: 104), (Left: width - 10 - 92, X: 230, Y: 102) };
            foreach (var b in buttons)
            {
                int checkedTexels = 0;
                for (int y = 0; y < 92; y++)
                    for (int x = 0; x < 92; x++)
                    {
                        var texel = Atlas[b.X + x, b.Y + y];
                        if (texel.A != 255) continue;
                        checkedTexels++;
                        var p = image[b.Left + x, top + y];
                        Assert.That(Math.Max(Math.Abs(p.R - texel.R), Math.Max(Math.Abs(p.G - texel.G), Math.Abs(p.B - texel.B))), Is.LessThanOrEqualTo(1),
                            $"{width}x{height}: button from atlas ({b.X},{b.Y}) texel ({x},{y}) at screen ({b.Left + x},{top + y})");
                    }
                Assert.That(checkedTexels, Is.GreaterThan(92 * 92 / 2));
            }
            // The health bar at (10,10)-(220,53): atlas (250, 50), inside the pink bar, lands at 10 + (250-2)·210/421, 10 + (50-2)·43/87.
            Pixels.AssertColor(image, 10 + (int)(248 * 210f / 421f), 10 + (int)(48 * 43f / 87f), (240, 50, 140), 12, "pink health bar");
            Pixels.AssertColor(image, 5, 5, Pixels.CadetBlue, 0, "sky left of and above the health bar");
        }
    }
}
