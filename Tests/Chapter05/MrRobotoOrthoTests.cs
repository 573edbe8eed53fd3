using GameApplication.Chapters.C05_Transformations;
using Tests.Support;

namespace Tests.Chapter05;

/// <summary>1.5.10.1 Mr.Roboto under GL.Ortho(-25·aspect, 25·aspect, -25, 25, -25, 25).</summary>
[TestOf(typeof(MrRobotoOrtho))]
public class MrRobotoOrthoTests
{
    [Test]
    public void OrthoRobotHead() => Probe.AssertOrthoRobotHead("mr-roboto-ortho");

    /// <summary>The head centre where an independent re-implementation of the book's maths puts it at 800x600.</summary>
    [Test]
    public void OrthoRobotHeadCentre() =>
        Pixels.AssertColor(TestRender.Frame("mr-roboto-ortho", 0, 800, 600), 400, 242, Probe.Red, message: "head centre (400, 242)");
}
