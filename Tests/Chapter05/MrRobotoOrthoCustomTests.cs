using GameApplication.Chapters.C05_Transformations;

namespace Tests.Chapter05;

/// <summary>1.5.10.1 Mr.Roboto under our Matrix4.Ortho: the head where GL.Ortho puts it.</summary>
[TestOf(typeof(MrRobotoOrthoCustom))]
public class MrRobotoOrthoCustomTests
{
    [Test]
    public void OrthoRobotHead() => Probe.AssertOrthoRobotHead("mr-roboto-ortho-custom");
}
