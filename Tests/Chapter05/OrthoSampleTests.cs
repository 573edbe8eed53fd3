using GameApplication.Chapters.C05_Transformations;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.7 GL.Ortho(-5, 5, -5, 5, -5, 5): the box demo shrunk to a fifth about the centre.</summary>
[TestOf(typeof(OrthoSample))]
public class OrthoSampleTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("ortho", 0, AxesProbe.OrthoFive, "XYZ");

    [Test]
    public void OrthoShrinksByFive()
    {
        var image = TestRender.Frame("ortho", 0);
        var pv = Matrix4.Ortho(-5, 5, -5, 5, -5, 5) * LookAtView;
        AssertNear(image, pv, new Vector3(0, 0.8f, 0), Green, "Y axis");
        AssertNear(image, pv, new Vector3(0.2f, 0, -0.25f), Red, "cube", radius: 1);
    }
}
