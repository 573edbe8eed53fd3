using GameApplication.Chapters.C05_Transformations;

namespace Tests.Chapter05;

/// <summary>1.5.10.2 the stack example on our MatrixStack: the sub-cube where GL's stack puts it.</summary>
[TestOf(typeof(OwnStackCustom))]
public class OwnStackCustomTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("own-stack-custom", 0, AxesProbe.Stack, "XYZ");

    [Test]
    public void OwnStackSubCubeIsRelativeToCubeTwo() => Probe.AssertOwnStackSubCubeIsRelativeToCubeTwo("own-stack-custom");
}
