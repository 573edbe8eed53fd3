using GameApplication.Chapters.C08_TextureMapping;
using Tests.Support;
using static Tests.Chapter08.PlanesProbe;

namespace Tests.Chapter08;

/// <summary>1.8.9 step S6: with blending the houses' transparent texels show what is behind them.</summary>
[TestOf(typeof(TexturedPlanesBlended))]
public sealed class TexturedPlanesBlendedTests
{
    [Test]
    public void TransparentHouseTexelsShowTheTaxiBehind()
    {
        var at = Pixel(TransparentCorner, House1Model);
        var blended = TestRender.Frame("textured-planes-6-blended", 0);
        var behind = TestRender.Frame("textured-planes-3-taxi", 0)[at.X, at.Y];
        Pixels.AssertColor(blended, at.X, at.Y, (behind.R, behind.G, behind.B), 1, "S6: the taxi shows through");
    }

    [Test]
    public void OpaqueTexelsIgnoreBlending()
    {
        var d = Pixel(Wall, House1Model);
        var (r, g, b, _) = TestRender.Frame("textured-planes-5-houses", 0)[d.X, d.Y];
        Pixels.AssertColor(TestRender.Frame("textured-planes-6-blended", 0), d.X, d.Y, (r, g, b), 0, "the hut's wall as in S5");
    }
}
