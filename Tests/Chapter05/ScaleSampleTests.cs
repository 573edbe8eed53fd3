using GameApplication.Chapters.C05_Transformations;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.4.3 ScaleSample: the axes scaled by 2 (off the screen) and by a quarter (the exercise).</summary>
[TestOf(typeof(ScaleSample))]
public class ScaleSampleTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("scale-quarter", 0, Matrix4.Scale(0.25f), "XY");

    [TestCase("scale-2", 2.0f)]
    [TestCase("scale-quarter", 0.25f)]
    public void ScaledAxisTips(string sceneId, float scale)
    {
        var image = TestRender.Frame(sceneId, 0);
        var model = Matrix4.Scale(scale);
        AssertNear(image, model, new Vector3(0.95f / Math.Max(scale, 1), 0, 0), Red, "X axis near its tip");
        AssertNear(image, model, new Vector3(0, 0.95f / Math.Max(scale, 1), 0), Green, "Y axis near its tip");
        if (scale < 1) AssertNear(image, model, new Vector3(1.3f, 0, 0), Grey, "grid just past the X tip");
    }
}
