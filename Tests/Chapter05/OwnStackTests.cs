using GameApplication.Chapters.C05_Transformations;

namespace Tests.Chapter05;

/// <summary>1.5.10.2 the stack example with GL's stack: the blue sub-cube placed relative to cube two.</summary>
[TestOf(typeof(OwnStack))]
public class OwnStackTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("own-stack", 0, AxesProbe.Stack, "XYZ");

    [Test]
    public void OwnStackSubCubeIsRelativeToCubeTwo() => Probe.AssertOwnStackSubCubeIsRelativeToCubeTwo("own-stack");
}
