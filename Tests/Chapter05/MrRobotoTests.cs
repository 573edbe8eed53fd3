using GameApplication.Chapters.C05_Transformations;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>
/// 1.5.9 Mr.Roboto: standing (mr-roboto-static), limbs turning about their centres (mr-roboto-elbow, seen from the side),
/// walking with pivots (mr-roboto from the book's camera, mr-roboto-side from the elbow's), and the swing's timeline.
/// </summary>
[TestOf(typeof(MrRoboto))]
public class MrRobotoTests
{
    // The robot stands over the origin: his legs hide the Y axis.
    [TestCase("mr-roboto-static")]
    [TestCase("mr-roboto")]
    public void AxesShow(string sceneId) => AxesProbe.AssertAxesShow(sceneId, 0, AxesProbe.Robot, "XZ");

    // The 1.5.9 timeline: the left arm starts at -15 moving up at 50°/s, reaches +20 at t = 0.7 s
    // (frame 42), turns, and reaches -20 at t = 1.5 s (frame 90).
    [TestCase(0, -15.0f)]
    [TestCase(42, 20.0f)]
    [TestCase(90, -20.0f)]
    public void MrRobotoHeadAndSwingingHand(int frame, float leftArmDegrees) => AssertRobotHeadAndSwingingHand("mr-roboto", frame, leftArmDegrees);

    /// <summary>The head and body where an independent re-implementation of the book's maths puts them at 800x600.</summary>
    [Test]
    public void MrRobotoHeadBox()
    {
        var image = TestRender.Frame("mr-roboto-static", 0, 800, 600);
        // Head (379,140)-(421,172), body (373,171)-(427,234).
        Pixels.AssertColor(image, 400, 156, Red, message: "head middle");
        Pixels.AssertColor(image, 400, 200, Green, message: "body middle");
        Pixels.AssertColor(image, 400, 134, Pixels.CadetBlue, message: "above the head");
        Pixels.AssertColor(image, 395, 143, Red, message: "just inside the head's top");
    }

    /// <summary>
    /// The pivot lesson from our maths, seen from the side (eye (8, 4, 0), target (0, 2.5, 0)): the right arm (magenta,
    /// the part nearest this camera) turned about its top is its centre-turned self moved by (0, 1, 0) − R·(0, 1, 0),
    /// 0.35 units across the view at ±20°, more than the arm is wide (0.5). So a point of the hand of the pivoted arm
    /// (half-way to the edge the shift moves away from) lies outside the centre-turned arm, and the other way round:
    /// each picture has magenta where the other has none.
    /// </summary>
    [TestCase(42, 20.0f)]
    [TestCase(90, -20.0f)]
    public void TheHandHangsFromTheShoulderOnlyWithPivots(int frame, float leftArmDegrees)
    {
        const int Width = 800, Height = 600;
        var pv = Matrix4.Perspective(60.0f, (float)Width / Height, 0.01f, 1000.0f)
            * Matrix4.LookAt(new Vector3(8, 4, 0), new Vector3(0, 2.5f, 0), Up);
        float rightArm = -leftArmDegrees;
        // On the arm's face towards the camera (x = +1 of the cube), near the hand (y = -0.85), half-way out in z.
        float towards = -0.5f * MathF.Sign(rightArm);
        var pivotHand = Project(pv * LimbModel(2.0f, 2.25f, rightArm, pivot: true), new Vector3(1, -0.85f, towards), Width, Height);
        var centreHand = Project(pv * LimbModel(2.0f, 2.25f, rightArm, pivot: false), new Vector3(1, -0.85f, -towards), Width, Height);
        Assert.That(Math.Abs(pivotHand.X - centreHand.X), Is.GreaterThan(20), "the two hands are apart across the view");

        var pivoted = TestRender.Frame("mr-roboto-side", frame, Width, Height);
        var elbow = TestRender.Frame("mr-roboto-elbow", frame, Width, Height);
        Pixels.AssertColor(pivoted, pivotHand.X, pivotHand.Y, Magenta, message: $"with pivots, the right hand at {rightArm}° hangs from the shoulder at {pivotHand}");
        Pixels.AssertColor(elbow, centreHand.X, centreHand.Y, Magenta, message: $"turning about its centre, the right hand at {rightArm}° is at {centreHand}");
        Assert.That(Pixels.AnyNear(elbow, pivotHand.X, pivotHand.Y, 2, Magenta), Is.False, $"turning about its centre, no hand at the pivoted hand's place {pivotHand}");
        Assert.That(Pixels.AnyNear(pivoted, centreHand.X, centreHand.Y, 2, Magenta), Is.False, $"with pivots, no hand at the centre-turned hand's place {centreHand}");
    }

    [Test]
    public void MrRobotoSwingsAtFiftyDegreesASecondAndTurnsAtTwenty()
    {
        var robot = new MrRoboto();
        robot.Update(0.1f);
        Assert.That(new[] { robot.LeftArmRot, robot.RightArmRot, robot.LeftLegRot, robot.RightLegRot },
            Is.EqualTo(new[] { -10f, 10f, 10f, -10f }).Within(1e-4f));

        var jump = new MrRoboto();
        jump.Update(0.8f); // -15 + 40 = 25 is clamped to 20, and the limb turns round
        Assert.That(jump.LeftArmRot, Is.EqualTo(20f));
        Assert.That(jump.RightArmRot, Is.EqualTo(-20f));
        jump.Update(0.1f);
        Assert.That(jump.LeftArmRot, Is.EqualTo(15f).Within(1e-4f), "moving back down");
        Assert.That(jump.RightArmRot, Is.EqualTo(-15f).Within(1e-4f));

        var standing = new MrRoboto(RobotJoints.None);
        standing.Update(1.0f);
        Assert.That(standing.LeftArmRot, Is.EqualTo(-15f), "the standing robot does not animate");
    }

    [Test]
    public void MrRobotoStaysWithinTwentyDegrees()
    {
        var robot = new MrRoboto();
        for (int i = 0; i < 600; i++)
        {
            robot.Update(1 / 60f);
            Assert.That(Math.Abs(robot.LeftArmRot), Is.LessThanOrEqualTo(20f));
        }
    }
}
