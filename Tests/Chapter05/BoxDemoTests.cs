using GameApplication.Chapters.C05_Transformations;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.5.1 the box demo: the grid, then a red cube scaled, rotated 73° on Y and 45° on X, moved to (0.20, 0, -0.25).</summary>
[TestOf(typeof(BoxDemo))]
public class BoxDemoTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("box-demo", 0, AxesProbe.NoProjectionLookAt, "XYZ");

    [Test]
    public void AxisTipsSeenFromLookAt() => AssertAxisTipsSeenFromLookAt("box-demo");

    [Test]
    public void BoxDemoCubeCentre()
    {
        var image = TestRender.Frame("box-demo", 0);
        AssertAt(image, LookAtView * Matrix4.Translate(new Vector3(0.20f, 0, -0.25f)), Origin, Red, "cube centre");
    }

    /// <summary>The cube's box where an independent re-implementation of the book's maths puts it at 800x600.</summary>
    [Test]
    public void BoxDemoCubeBox()
    {
        var image = TestRender.Frame("box-demo", 0, 800, 600);
        // Cube bbox (493,269)-(562,319), centre (527,294).
        Pixels.AssertColor(image, 527, 294, Red, message: "cube centre");
        Pixels.AssertColor(image, 485, 294, Pixels.CadetBlue, message: "left of the cube");
        Pixels.AssertColor(image, 570, 294, Pixels.CadetBlue, message: "right of the cube");
    }
}
