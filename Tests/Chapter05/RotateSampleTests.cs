using GameApplication.Chapters.C05_Transformations;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.4.2 the rotate exercise: 90° about X, then 180° about Z, and the grid faces the viewer.</summary>
[TestOf(typeof(RotateSample))]
public class RotateSampleTests
{
    static readonly Matrix4 Model = Matrix4.AngleAxis(90, 1, 0, 0) * Matrix4.AngleAxis(180, 0, 0, 1);

    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("rotate", 0, Model, "XZ");

    [Test]
    public void RotatedAxes()
    {
        var image = TestRender.Frame("rotate", 0);
        AssertNear(image, Model, new Vector3(0.5f, 0, 0), Red, "X axis (points left)");
        AssertNear(image, Model, new Vector3(0, 0, 0.5f), Blue, "Z axis (points down)");
        AssertNear(image, Model, new Vector3(0.5f, 0, 0.25f), Pixels.CadetBlue, "between grid lines", radius: 0);
    }
}
