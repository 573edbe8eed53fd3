using GameApplication.Chapters.C05_Transformations;

namespace Tests.Chapter05;

/// <summary>1.5.10 MatrixDemo1 with GL's matrices: a red cube at (-2, 1, 3) and a green one, from (10, 4, 0).</summary>
[TestOf(typeof(MatrixDemo1))]
public class MatrixDemo1Tests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("matrix-demo", 0, AxesProbe.Demo1, "XYZ");

    [Test]
    public void MatrixDemoCubes() => Probe.AssertMatrixDemoCubes("matrix-demo");
}
