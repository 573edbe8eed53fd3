using Tests.Support;

namespace Tests.Chapter05;

/// <summary>
/// Expected screen positions for section 1.5 (computed by an independent re-implementation of the
/// book's maths, at the book's 800x600), probed in 800x600 renders: a second opinion beside the probes
/// projected with Math_Implementation.
/// </summary>
public class SpecNumberTests
{
    const int W = 800, H = 600;
    static readonly (int, int, int) Red = (255, 0, 0), Green = (0, 255, 0), Blue = (0, 0, 255), Grey = (128, 128, 128);

    [Test]
    public void LookAtAxisTips()
    {
        var image = TestRender.Frame("look-at", 0, W, H);
        // Tips X (682.8, 422.5), Y (400, 55.1), Z (117.2, 422.5); probe 90% of the way out from (400, 300).
        Assert.That(Pixels.AnyNear(image, 400 + (int)(0.9 * 282.8), 300 + (int)(0.9 * 122.5), 1, Red), Is.True, "X");
        Assert.That(Pixels.AnyNear(image, 400, 300 - (int)(0.9 * 244.9), 1, Green), Is.True, "Y");
        Assert.That(Pixels.AnyNear(image, 400 - (int)(0.9 * 282.8), 300 + (int)(0.9 * 122.5), 1, Blue), Is.True, "Z");
        Assert.That(Pixels.AnyNear(image, 400, 40, 3, Green), Is.False, "Y stops at 55 (the book's LookAt bug would reach the top edge)");
    }

    [Test]
    public void PerspectiveGridFarCorner()
    {
        var image = TestRender.Frame("perspective", 0, W, H);
        Assert.That(Pixels.AnyNear(image, 400, 153, 2, Grey), Is.True, "far corner (-10, 0, -10) at (400, 153)");
        Assert.That(Pixels.AnyNear(image, 400, 140, 4, Grey), Is.False, "nothing above it (the book's bug puts it at 101)");
    }

    [Test]
    public void MrRobotoHeadBox()
    {
        var image = TestRender.Frame("mr-roboto-static", 0, W, H);
        // Head (379,140)-(421,172), body (373,171)-(427,234).
        Pixels.AssertColor(image, 400, 156, Red, message: "head middle");
        Pixels.AssertColor(image, 400, 200, Green, message: "body middle");
        Pixels.AssertColor(image, 400, 134, Pixels.CadetBlue, message: "above the head");
        Pixels.AssertColor(image, 395, 143, Red, message: "just inside the head's top");
    }

    [Test]
    public void OrthoRobotHeadCentre() =>
        Pixels.AssertColor(TestRender.Frame("mr-roboto-ortho", 0, W, H), 400, 242, Red, message: "head centre (400, 242)");

    [Test]
    public void BoxDemoCubeBox()
    {
        var image = TestRender.Frame("box-demo", 0, W, H);
        // Cube bbox (493,269)-(562,319), centre (527,294).
        Pixels.AssertColor(image, 527, 294, Red, message: "cube centre");
        Pixels.AssertColor(image, 485, 294, Pixels.CadetBlue, message: "left of the cube");
        Pixels.AssertColor(image, 570, 294, Pixels.CadetBlue, message: "right of the cube");
    }
}
