using GameFramework;
using GameHosting;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using GameApplication.Chapters.C05_Transformations;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.7 Perspective(60°, aspect, 0.1, 100) from (10, 10, 10), and the Perspective helper against our Matrix4.Perspective.</summary>
[TestOf(typeof(PerspectiveSample))]
public class PerspectiveSampleTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("perspective", 0, AxesProbe.Perspective, "XYZ");

    [Test]
    public void PerspectiveYAxisAndCube()
    {
        var image = TestRender.Frame("perspective", 0);
        var pv = Matrix4.Perspective(60, (float)W / H, 0.1f, 100) * Matrix4.LookAt(new Vector3(10, 10, 10), Origin, Up);
        AssertNear(image, pv, new Vector3(0, 0.7f, 0), Green, "Y axis");
        AssertNear(image, pv, new Vector3(-10, 0, -10), Grey, "far grid corner", radius: 2);
        AssertNear(image, pv, new Vector3(0.2f, 0, -0.25f), Red, "the tiny cube", radius: 1);
    }

    /// <summary>The far corner where an independent re-implementation of the book's maths puts it at 800x600.</summary>
    [Test]
    public void PerspectiveGridFarCorner()
    {
        var image = TestRender.Frame("perspective", 0, 800, 600);
        Assert.That(Pixels.AnyNear(image, 400, 153, 2, Grey), Is.True, "far corner (-10, 0, -10) at (400, 153)");
        Assert.That(Pixels.AnyNear(image, 400, 140, 4, Grey), Is.False, "nothing above it (the book's bug puts it at 101)");
    }

    [Test]
    public void PerspectiveHelperBuildsTheSameProjectionAsMatrix4()
    {
        using var context = new OffscreenContext(8, 8);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        MatrixScene.Perspective(60, 4f / 3f, 0.01f, 1000f);
        GLMatrices.AssertClose(GLMatrices.Read(GetPName.ProjectionMatrix), Matrix4.Perspective(60, 4f / 3f, 0.01f, 1000f), 1e-4f, "projection");
        GL.MatrixMode(MatrixMode.Modelview);
    }
}
