using GameApplication.Chapters.C08_TextureMapping;
using Tests.Support;
using static Tests.Chapter08.PlanesProbe;

namespace Tests.Chapter08;

/// <summary>1.8.9 step S7: drawn nearest first, the near house's transparent texels write depth and cut the far house.</summary>
[TestOf(typeof(TexturedPlanesWrongOrder))]
public sealed class TexturedPlanesWrongOrderTests
{
    [Test]
    public void WrongOrderCutsTheFarHouseOnlyInsideTheNearQuad()
    {
        var right = TestRender.Frame("textured-planes-6-blended", 0);
        var wrong = TestRender.Frame("textured-planes-7-wrong-order", 0);
        var nearQuad = QuadOnScreen(House2Model);
        int differing = 0, outside = 0;
        for (int y = 0; y < right.Height; y++)
            for (int x = 0; x < right.Width; x++)
                if (right[x, y] != wrong[x, y])
                {
                    differing++;
                    if (!InsideQuad(nearQuad, x, y)) outside++;
                }
        Assert.That(differing, Is.GreaterThan(300), "the brown hut loses a visible part");
        Assert.That(outside, Is.LessThanOrEqualTo(differing / 50), "differences lie inside the green hut's quad (edge pixels aside)");
    }
}
