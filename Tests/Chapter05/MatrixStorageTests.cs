using GameApplication.Chapters.C05_Transformations;
using Math_Implementation;

namespace Tests.Chapter05;

/// <summary>1.5.10 the storage exercise: our row-major Matrix4 copied into GL's column-major order by hand.</summary>
[TestOf(typeof(MatrixStorage))]
public class MatrixStorageTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("matrix-storage", 0, AxesProbe.Demo1, "XYZ");

    [Test]
    public void MatrixDemoCubes() => Probe.AssertMatrixDemoCubes("matrix-storage");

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
}
