using GameApplication.Chapters.C05_Transformations;
using GameHosting;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.6 three cubes, each between PushMatrix and PopMatrix, and GL's stack guarantees.</summary>
[TestOf(typeof(MatrixStacks))]
public class MatrixStacksTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("matrix-stack", 0, AxesProbe.NoProjectionLookAt, "XYZ");

    /// <summary>
    /// Each cube's transform starts again from the view, so its centre is the view times its own translation only;
    /// without the Pop before it, the blue and green cubes would be moved by the red cube's scaled, rotated frame
    /// and land within a few pixels of it.
    /// </summary>
    [Test]
    public void EachCubeSitsAtItsOwnTranslationFromTheView()
    {
        var image = TestRender.Frame("matrix-stack", 0);
        AssertAt(image, LookAtView, new Vector3(0.20f, 0, -0.25f), Red, "red cube at (0.20, 0, -0.25)");
        AssertAt(image, LookAtView, new Vector3(-0.25f, 0.1f, 0.2f), Blue, "blue cube at (-0.25, 0.1, 0.2)");
        AssertAt(image, LookAtView, new Vector3(0, 0.3f, 0), Green, "green cube at (0, 0.3, 0)");
    }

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
        GLMatrices.AssertClose(GLMatrices.Read(GetPName.ModelviewMatrix), new Matrix4(), 0, "Pop restores the matrix under it");
        GL.PopMatrix();
        Assert.That(GL.GetError(), Is.EqualTo(ErrorCode.StackUnderflow), "popping the last matrix");
    }
}
