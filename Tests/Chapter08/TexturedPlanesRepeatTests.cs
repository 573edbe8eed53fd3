using GameApplication.Chapters.C08_TextureMapping;
using Tests.Support;
using static Tests.Chapter08.PlanesProbe;

namespace Tests.Chapter08;

/// <summary>1.8.11 on your own: taxi UVs from -2 to 2 with Repeat tile the picture 4x4.</summary>
[TestOf(typeof(TexturedPlanesRepeat))]
public sealed class TexturedPlanesRepeatTests
{
    [Test]
    public void RepeatTilesTheTaxiFourByFour()
    {
        var image = TestRender.Frame("textured-planes-repeat", 0);
        var houseQuads = new[] { House1Model, House2Model }.Select(m => QuadOnScreen(m)).ToArray();
        int yellow = 0, hidden = 0;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
            {
                // Tile (i, j) spans a quarter of the quad; its cab is at (0.33, 0.8) within the tile, left of the TAXI lettering.
                var at = Pixel(TaxiPoint((i + 0.33f) / 4f, (j + 0.8f) / 4f));
                var p = image[at.X, at.Y];
                if (houseQuads.Any(q => InsideQuad(q, at.X, at.Y))) { hidden++; continue; } // a hut plane is in front
                if (p.R > 150 && p.G > 120 && p.B < 110) yellow++;
                else TestContext.Out.WriteLine($"tile ({i},{j}) at {at}: {p}");
            }
        Assert.That(yellow, Is.EqualTo(16 - hidden), "a yellow cab in each tile not behind a hut");
        Assert.That(hidden, Is.LessThanOrEqualTo(8), "most tiles are in the clear");
        var plain = TestRender.Frame("textured-planes-6-blended", 0);
        var corner = Pixel(TaxiPoint(0.33f / 4f, 0.8f / 4f));
        var sky = plain[corner.X, corner.Y];
        Assert.That(sky.B, Is.GreaterThan(sky.R + 60), $"without repeat that point is sky: {sky}");
    }
}
