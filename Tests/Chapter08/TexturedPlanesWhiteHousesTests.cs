using GameApplication.Chapters.C08_TextureMapping;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter08.PlanesProbe;

namespace Tests.Chapter08;

/// <summary>1.8.9 step S4: the two house planes, white (texturing off), where their transform chains put them.</summary>
[TestOf(typeof(TexturedPlanesWhiteHouses))]
public sealed class TexturedPlanesWhiteHousesTests
{
    [Test]
    public void BothHousePlanesAreWhereTheirTransformsPutThemAndWhite()
    {
        var image = TestRender.Frame("textured-planes-4-white-houses", 0);
        var taxiOnly = TestRender.Frame("textured-planes-3-taxi", 0);
        var near = QuadOnScreen(House2Model);
        // House 2's centre, and a point of house 1 that house 2 does not cover.
        var centre2 = Pixel(Vector3.Zero, House2Model);
        var right1 = Pixel(new Vector3(0.4f, 0.3f, 0f), House1Model);
        Assert.That(InsideQuad(near, right1.X, right1.Y), Is.False, "the house 1 probe is clear of house 2's plane");
        foreach (var (at, what) in new[] { (centre2, "house 2's centre"), (right1, "house 1 beside house 2") })
        {
            var before = taxiOnly[at.X, at.Y];
            Assert.That((before.R, before.G, before.B), Is.Not.EqualTo(((byte)255, (byte)255, (byte)255)), $"{what}: S3 has no white there");
            Pixels.AssertColor(image, at.X, at.Y, Pixels.White, 0, what);
        }
        // The planes reach 1 unit below the floor (y = 0.5 - 1.5): the grid wrote no depth, so they are drawn over it.
        var below = Pixel(new Vector3(0f, -0.45f, 0f), House2Model);
        Pixels.AssertColor(image, below.X, below.Y, Pixels.White, 0, "house 2 below the floor, over the grid");
    }
}
