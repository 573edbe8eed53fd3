using GameApplication.Chapters.C08_TextureMapping;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter08;

/// <summary>1.8.9, the fix for S7: S7's nearest-first list sorted far to near gives S6's picture.</summary>
[TestOf(typeof(TexturedPlanesSorted))]
public sealed class TexturedPlanesSortedTests
{
    [Test]
    public void SortingS7sListDrawsTheHousesInS6sOrder()
    {
        Assert.That(Vector3.Distance(TexturedPlanes.CameraPosition, TexturedPlanesWhiteHouses.House1Position),
            Is.GreaterThan(Vector3.Distance(TexturedPlanes.CameraPosition, TexturedPlanesWhiteHouses.House2Position)), "house 1 is the far one");
        var right = TestRender.Frame("textured-planes-6-blended", 0);
        var sorted = TestRender.Frame("textured-planes-8-sorted", 0);
        Assert.That(sorted.SameAs(right), Is.True, "sorting by distance draws house 1 (8.5 away) before house 2 (6.4 away), as S6");
        Assert.That(sorted.SameAs(TestRender.Frame("textured-planes-7-wrong-order", 0)), Is.False, "and not S7's cut picture");
    }
}
