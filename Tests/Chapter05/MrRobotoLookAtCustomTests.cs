using GameApplication.Chapters.C05_Transformations;

namespace Tests.Chapter05;

/// <summary>1.5.10.1 Mr.Roboto through our Matrix4.Frustum and Matrix4.LookAt: at the bottom of the swing (frame 90, left arm -20°).</summary>
[TestOf(typeof(MrRobotoLookAtCustom))]
public class MrRobotoLookAtCustomTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("mr-roboto-lookat-custom", 0, AxesProbe.Robot, "XZ");

    [Test]
    public void MrRobotoHeadAndSwingingHand() => Probe.AssertRobotHeadAndSwingingHand("mr-roboto-lookat-custom", 90, -20.0f);
}
