using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.7 culling and winding: the counter-clockwise triangle shows, and is culled once FrontFace is Cw.</summary>
[TestOf(typeof(Culling))]
public sealed class CullingTests
{
    [Test]
    public void CullingShowsTheCcwTriangleAndHidesItWhenFrontFaceIsCw()
    {
        Pixels.AssertColor(TestRender.Frame("culling", 0), 250, 120, Pixels.White, message: "CCW triangle, back faces culled");
        Assert.That(Drawn.Count(TestRender.Frame("culling", 30)), Is.Zero, "after FrontFace(Cw)");
    }
}
