using BenchmarkDotNet.Attributes;
using BenchmarkDotNet.Configs;
using Math_Implementation;
using Numerics = System.Numerics;

namespace Benchmarks;

/// <summary>
/// The book's <see cref="Matrix4"/> (a class over a row-major float[16], every operation a new matrix; inverse by
/// cofactors in double) against <see cref="Numerics.Matrix4x4"/> (a struct, SIMD where it can). The same
/// camera and model matrices in both; Numerics uses row vectors, so its products are in the other order.
/// </summary>
[GroupBenchmarksBy(BenchmarkLogicalGroupRule.ByCategory), CategoriesColumn]
public class MatrixBenchmarks
{
    Matrix4 a = null!, b = null!;
    Numerics.Matrix4x4 na, nb;
    readonly Vector3 eye = new(3, 4, 5), target = new(0, 0.5f, 0), up = new(0, 1, 0);

    [GlobalSetup]
    public void Setup()
    {
        a = Matrix4.Translate(new Vector3(1, 2, 3)) * Matrix4.AngleAxis(30, new Vector3(0, 1, 0)) * Matrix4.Scale(new Vector3(2, 2, 2));
        b = Matrix4.LookAt(eye, target, up);
        na = ToNumerics(a);
        nb = ToNumerics(b);
    }

    static Numerics.Matrix4x4 ToNumerics(Matrix4 m)
    {
        var t = Matrix4.Transpose(m).Matrix; // column vectors → row vectors
        return new(t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7], t[8], t[9], t[10], t[11], t[12], t[13], t[14], t[15]);
    }

    [Benchmark(Baseline = true), BenchmarkCategory("multiply")]
    public Matrix4 Matrix4Multiply() => a * b;

    [Benchmark, BenchmarkCategory("multiply")]
    public Numerics.Matrix4x4 NumericsMultiply() => nb * na;

    [Benchmark(Baseline = true), BenchmarkCategory("inverse")]
    public Matrix4 Matrix4Inverse() => Matrix4.Inverse(a);

    [Benchmark, BenchmarkCategory("inverse")]
    public Numerics.Matrix4x4 NumericsInvert() { Numerics.Matrix4x4.Invert(na, out var r); return r; }

    [Benchmark(Baseline = true), BenchmarkCategory("LookAt")]
    public Matrix4 Matrix4LookAt() => Matrix4.LookAt(eye, target, up);

    [Benchmark, BenchmarkCategory("LookAt")]
    public Numerics.Matrix4x4 NumericsLookAt() =>
        Numerics.Matrix4x4.CreateLookAt(new(eye.X, eye.Y, eye.Z), new(target.X, target.Y, target.Z), new(up.X, up.Y, up.Z));
}
