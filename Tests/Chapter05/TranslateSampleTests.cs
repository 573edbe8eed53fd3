using GameApplication.Chapters.C05_Transformations;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.4.1 GL.Translate(0.5, 0.5, 0.5) before the grid: the axes move up and right.</summary>
[TestOf(typeof(TranslateSample))]
public class TranslateSampleTests
{
    static readonly Matrix4 Model = Matrix4.Translate(new Vector3(0.5f, 0.5f, 0.5f));

    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("translate", 0, Model, "XY");

    [Test]
    public void TranslatedAxes()
    {
        var image = TestRender.Frame("translate", 0);
        AssertNear(image, Model, new Vector3(0.25f, 0, 0), Red, "X axis");
        AssertNear(image, Model, new Vector3(0, 0.4f, 0), Green, "Y axis");
        AssertNear(image, Model, new Vector3(-1.0f, 0, 0), Grey, "grid");
    }
}
