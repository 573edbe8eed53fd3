using GameApplication.Chapters.C05_Transformations;

namespace Tests.Chapter05;

/// <summary>1.5.10 MatrixDemo1 with our Matrix4 given to GL.MultMatrix: the cubes where GL's matrices put them.</summary>
[TestOf(typeof(MatrixDemo1Custom))]
public class MatrixDemo1CustomTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("matrix-demo-custom", 0, AxesProbe.Demo1, "XYZ");

    [Test]
    public void MatrixDemoCubes() => Probe.AssertMatrixDemoCubes("matrix-demo-custom");
}
