using GameApplication.Chapters.C05_Transformations;
using Tests.Support;

namespace Tests.Chapter05;

/// <summary>1.5.8 GL.Ortho(0, width, height, 0, -1, 1): one unit per pixel, origin top-left, y down.</summary>
[TestOf(typeof(PixelPerfect))]
public class PixelPerfectTests
{
    [Test]
    public void PixelPerfectSquareCoversExactlyPixelsFourToSeven()
    {
        var image = TestRender.Frame("pixel-perfect", 0);
        for (int y = 2; y < 10; y++)
            for (int x = 2; x < 10; x++)
            {
                bool inside = x >= 4 && x <= 7 && y >= 4 && y <= 7;
                Pixels.AssertColor(image, x, y, inside ? (255, 255, 255) : (95, 158, 160), message: "square 4..7");
            }
        for (int x = 19; x < 62; x++)
            Pixels.AssertColor(image, x, 90, x >= 20 && x < 60 && x % 2 == 0 ? (255, 255, 255) : (95, 158, 160), message: "1-px bars");
        Pixels.AssertColor(image, 20, 20, (255, 255, 255), message: "rectangle top-left");
        Pixels.AssertColor(image, 119, 69, (255, 255, 255), message: "rectangle bottom-right");
        Pixels.AssertColor(image, 120, 69, (95, 158, 160), message: "right of the rectangle");
    }
}
