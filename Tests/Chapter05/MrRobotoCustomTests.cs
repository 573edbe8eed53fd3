using GameApplication.Chapters.C05_Transformations;

namespace Tests.Chapter05;

/// <summary>1.5.10.2 Mr.Roboto on our MatrixStack: at the top of the swing (frame 42, left arm +20°) as with GL's stack.</summary>
[TestOf(typeof(MrRobotoCustom))]
public class MrRobotoCustomTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("mr-roboto-custom", 0, AxesProbe.Robot, "XZ");

    [Test]
    public void MrRobotoHeadAndSwingingHand() => Probe.AssertRobotHeadAndSwingingHand("mr-roboto-custom", 42, 20.0f);
}
