using GameApplication.Chapters.C08_TextureMapping;
using Tests.Support;
using static Tests.Chapter08.PlanesProbe;

namespace Tests.Chapter08;

/// <summary>1.8.9 step S5: both houses from one atlas; without blending the transparent texels show black.</summary>
[TestOf(typeof(TexturedPlanesHouses))]
public sealed class TexturedPlanesHousesTests
{
    [Test]
    public void TransparentHouseTexelsAreBlackWithoutBlending()
    {
        Assert.That(Houses[12, 12].A, Is.Zero);
        var at = Pixel(TransparentCorner, House1Model);
        var noBlend = TestRender.Frame("textured-planes-5-houses", 0);
        Pixels.AssertColor(noBlend, at.X, at.Y, (0, 0, 0), 0, "S5: alpha 0 texels are (0,0,0)");
    }

    [Test]
    public void HouseOneShowsItsOwnRectangleOfTheAtlas()
    {
        var d = Pixel(Wall, House1Model);
        Assert.That(InsideQuad(QuadOnScreen(House2Model), d.X, d.Y), Is.False, "the probe is clear of house 2's plane");
        var image = TestRender.Frame("textured-planes-5-houses", 0);
        var (r, g, b, _) = image[d.X, d.Y];
        Assert.That(r, Is.GreaterThan(b + 30), $"brown wood: {(r, g, b)}");
    }
}
