using GameApplication.Chapters.C05_Transformations;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.3 The grid and its axes with identity matrices: seen edge-on, X red across the middle, Y green up.</summary>
[TestOf(typeof(GridBaseline))]
public class GridBaselineTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("grid", 0, new Matrix4(), "XY");

    [Test]
    public void GridAxesWithIdentityMatrices()
    {
        var image = TestRender.Frame("grid", 0);
        var identity = new Matrix4();
        AssertNear(image, identity, new Vector3(0.5f, 0, 0), Red, "X axis");
        AssertNear(image, identity, new Vector3(0, 0.5f, 0), Green, "Y axis");
        AssertNear(image, identity, new Vector3(-0.5f, 0, 0), Grey, "grid line left of the origin");
    }
}
