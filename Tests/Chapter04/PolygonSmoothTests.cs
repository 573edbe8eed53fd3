using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.7 polygon smoothing: both triangles' interiors are white (Mesa does not smooth polygons; see
/// <see cref="PolygonSmoothAccumTests"/> for soft polygon edges).</summary>
[TestOf(typeof(PolygonSmooth))]
public sealed class PolygonSmoothTests
{
    [Test]
    public void SmoothedInteriorsAreWhite()
    {
        var image = TestRender.Frame("polygon-smooth", 0);
        Pixels.AssertColor(image, 90, 170, Pixels.White, message: "left triangle, smoothing off");
        Pixels.AssertColor(image, 290, 170, Pixels.White, message: "right triangle, smoothing on");
    }
}
