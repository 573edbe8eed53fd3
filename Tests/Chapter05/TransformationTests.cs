using GameApplication;
using GameApplication.Chapters.C05_Transformations;
using GameHosting;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace Tests.Chapter05;

/// <summary>
/// The 1.5 helpers against our own maths on a bare GL context (what GL builds equals what Matrix4
/// builds), GL's stack guarantees, Mr.Roboto's swing, the sphere, and the chapter's exercise list.
/// </summary>
public class TransformationTests
{
    sealed class Helpers : MatrixScene
    {
        public static void CallLookAt(Vector3 eye, Vector3 target, Vector3 up) =>
            LookAt(eye.X, eye.Y, eye.Z, target.X, target.Y, target.Z, up.X, up.Y, up.Z);
    }

    static Matrix4 ReadMatrix(GetPName which)
    {
        var columnMajor = new float[16];
        GL.GetFloat(which, columnMajor);
        return Matrix4.FromOpenGL(columnMajor);
    }

    static void AssertClose(Matrix4 actual, Matrix4 expected, float tolerance, string what)
    {
        for (int i = 0; i < 16; i++)
            Assert.That(actual.Matrix[i], Is.EqualTo(expected.Matrix[i]).Within(tolerance), $"{what} [{i / 4},{i % 4}]");
    }

    [TestCase(10f, 5f, 15f)]
    [TestCase(0.5f, 0.5f, 0.5f)]
    [TestCase(10f, 4f, 0f)]
    [TestCase(-5f, 5f, -2f)]
    public void LookAtHelperBuildsTheSameViewAsMatrix4(float x, float y, float z)
    {
        using var context = new OffscreenContext(8, 8);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        Helpers.CallLookAt(new Vector3(x, y, z), new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        var expected = Matrix4.LookAt(new Vector3(x, y, z), new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        AssertClose(ReadMatrix(GetPName.ModelviewMatrix), expected, 1e-4f, "view");
        // The camera sits at the origin of eye space.
        var eye = Matrix4.MultiplyPoint(ReadMatrix(GetPName.ModelviewMatrix), new Vector3(x, y, z));
        Assert.That(eye.Length, Is.LessThan(1e-4f));
    }

    [Test]
    public void PerspectiveHelperBuildsTheSameProjectionAsMatrix4()
    {
        using var context = new OffscreenContext(8, 8);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        MatrixScene.Perspective(60, 4f / 3f, 0.01f, 1000f);
        AssertClose(ReadMatrix(GetPName.ProjectionMatrix), Matrix4.Perspective(60, 4f / 3f, 0.01f, 1000f), 1e-4f, "projection");
        GL.MatrixMode(MatrixMode.Modelview);
    }

    // That GL post-multiplies like our model matrices (1.5.5.1's T·Rx·Ry·S) is OpenGLComparisonTests.BookTransformChainsMatchGL.

    [Test]
    public void StacksAreAtLeastAsDeepAsTheBookSays()
    {
        using var context = new OffscreenContext(8, 8);
        Assert.That(GL.GetInteger(GetPName.MaxModelviewStackDepth), Is.GreaterThanOrEqualTo(32));
        Assert.That(GL.GetInteger(GetPName.MaxProjectionStackDepth), Is.GreaterThanOrEqualTo(2));
        GL.MatrixMode(MatrixMode.Modelview);
        Assert.That(GL.GetInteger(GetPName.ModelviewStackDepth), Is.EqualTo(1), "there is always one matrix");
        GL.PushMatrix();
        GL.Translate(3, 0, 0);
        Assert.That(GL.GetInteger(GetPName.ModelviewStackDepth), Is.EqualTo(2));
        GL.PopMatrix();
        AssertClose(ReadMatrix(GetPName.ModelviewMatrix), new Matrix4(), 0, "Pop restores the matrix under it");
        GL.PopMatrix();
        Assert.That(GL.GetError(), Is.EqualTo(ErrorCode.StackUnderflow), "popping the last matrix");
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

    [Test]
    public void StorageExerciseOrderIsTheTransposeOfOurs()
    {
        float[] letters = Enumerable.Range(0, 16).Select(i => (float)i).ToArray(); // A = 0 ... P = 15
        string Name(float[] order) => new(order.Select(v => (char)('A' + (int)v)).ToArray());
        Assert.That(Name(letters), Is.EqualTo("ABCDEFGHIJKLMNOP"));
        Assert.That(Name(MatrixStorage.ToColumnMajor(letters)), Is.EqualTo("AEIMBFJNCGKODHLP"));
        var model = Matrix4.Translate(new Vector3(-2, 1, 3)) * Matrix4.AngleAxis(45, 1, 0, 0);
        Assert.That(MatrixStorage.ToColumnMajor(model.Matrix), Is.EqualTo(model.OpenGL));
    }

    [Test]
    public void SolarSystemHasOneSunAndTwoPlanetsEachWithAMoon()
    {
        Assert.That(SolarSystemLayout.Planets, Has.Length.EqualTo(2));
        foreach (var (planet, moon) in SolarSystemLayout.Planets)
        {
            Assert.That(planet.Radius, Is.GreaterThan(SolarSystemLayout.SunSize + planet.Size + moon.Radius + moon.Size), "the planet and its moon clear the sun");
            Assert.That(moon.Radius, Is.GreaterThan(planet.Size + moon.Size), "the moon clears its planet");
            Assert.That(planet.DegreesPerSecond, Is.Not.Zero);
            Assert.That(moon.DegreesPerSecond, Is.Not.Zero);
        }
    }

    static readonly string[] Exercises =
    [
        "polygon-modes", "culling", "polygon-smooth",
        "rotate", "scale-quarter", "box-demo", "matrix-stack", "ortho-aspect", "mr-roboto-elbow", "mr-roboto", "matrix-storage",
        "parent-child", "mr-roboto-custom", "solar-system", "solar-system-custom",
    ];

    [Test]
    public void EveryExerciseOfSectionsOneFourAndOneFiveIsMarkedWithAPrompt()
    {
        var ours = SceneCatalog.All.Where(s => s.Chapter is "1.4" or "1.5").ToList();
        Assert.That(ours.Where(s => s.IsExercise).Select(s => s.Id), Is.EquivalentTo(Exercises));
        foreach (var s in ours.Where(s => s.IsExercise))
            Assert.That(s.Teaches, Does.StartWith("Exercise: ").And.Contain("Reference"), s.Id);
    }
}
