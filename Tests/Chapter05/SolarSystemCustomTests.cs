using GameApplication.Chapters.C05_Transformations;

namespace Tests.Chapter05;

/// <summary>1.5.11 the solar system on our Matrix4 and MatrixStack: the bodies where our matrices put them.</summary>
[TestOf(typeof(SolarSystemCustom))]
public class SolarSystemCustomTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("solar-system-custom", 0, AxesProbe.Robot, "XYZ");

    [Test]
    public void EachBodyIsWhereOurMatricesPutIt() => Probe.AssertEachBodyIsWhereOurMatricesPutIt("solar-system-custom", 90);
}
