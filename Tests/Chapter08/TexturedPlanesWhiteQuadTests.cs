using GameApplication.Chapters.C08_TextureMapping;
using Tests.Support;
using static Tests.Chapter08.PlanesProbe;

namespace Tests.Chapter08;

/// <summary>1.8.9 step S2: the white quad on the plane x = 1.</summary>
[TestOf(typeof(TexturedPlanesWhiteQuad))]
public sealed class TexturedPlanesWhiteQuadTests
{
    [Test]
    public void WhiteQuadCornersAreWhereTheBooksScreenshotHasThem()
    {
        // The corners measured on the book's 800x600 Chapter7_tex2.png (1.8.9, S2), halved: TL (273,105), TR (433,90), BR (428,262), BL (295,316).
        var tl = Projector.ToPixel(TaxiPoint(0, 0), View);
        var tr = Projector.ToPixel(TaxiPoint(1, 0), View);
        var br = Projector.ToPixel(TaxiPoint(1, 1), View);
        var bl = Projector.ToPixel(TaxiPoint(0, 1), View);
        Assert.That(new[] { tl.X, tl.Y, tr.X, tr.Y, br.X, br.Y, bl.X, bl.Y },
            Is.EqualTo(new[] { 136.5f, 52.5f, 216.5f, 45f, 214f, 131f, 147.5f, 158f }).Within(3f));
        var image = TestRender.Frame("textured-planes-2-white-quad", 0);
        Pixels.AssertColor(image, Pixel(TaxiPoint(0.5f, 0.5f)).X, Pixel(TaxiPoint(0.5f, 0.5f)).Y, Pixels.White, 0, "quad centre");
    }
}
