using System.Globalization;
using BenchmarkDotNet.Attributes;
using GameApplication.Chapters.C09_Particles;
using GameFramework;
using GameHosting;
using Math_Implementation;

namespace Benchmarks;

/// <summary>
/// <see cref="ObjLoader.Load"/> on a 1,000,000-triangle OBJ file (positions, normals, <c>f v//vn</c> faces), written
/// to the temp folder at setup, so no large file is committed.
/// </summary>
public class ObjBenchmarks
{
    string path = null!;

    [GlobalSetup]
    public void Setup()
    {
        path = Path.Combine(Path.GetTempPath(), $"opengl1x-bench-{Environment.ProcessId}.obj");
        const int Rows = 500, Cols = 1000; // 500 000 quads = 1 000 000 triangles
        using var w = new StreamWriter(path);
        var c = CultureInfo.InvariantCulture;
        for (int r = 0; r <= Rows; r++)
            for (int k = 0; k <= Cols; k++)
                w.WriteLine(string.Create(c, $"v {k / (float)Cols:0.######} {r / (float)Rows:0.######} {MathF.Sin(k * 0.01f) * 0.1f:0.######}"));
        w.WriteLine("vn 0 0 1");
        for (int r = 0; r < Rows; r++)
            for (int k = 0; k < Cols; k++)
            {
                int a = r * (Cols + 1) + k + 1, b = a + 1, d = a + Cols + 1, e = d + 1;
                w.WriteLine($"f {a}//1 {b}//1 {e}//1");
                w.WriteLine($"f {a}//1 {e}//1 {d}//1");
            }
    }

    [GlobalCleanup]
    public void Cleanup() => File.Delete(path);

    [Benchmark]
    public int Load1MTriangles() => ObjLoader.Load(path).TriangleCount;
}

/// <summary>
/// One <c>Update(1/60)</c> of the book's snowstorm (1.9.2.3) in its steady state: a pool of 5000, 500 flakes born a
/// second and living about 5 s, so about 2,500 alive, some dying at the bottom and as many born at the top. The texture it loads needs a GL context at setup only.
/// </summary>
public class ParticleBenchmarks
{
    SnowstormParticleSystem snow = null!;

    [GlobalSetup]
    public void Setup()
    {
        Directory.SetCurrentDirectory(AppContext.BaseDirectory); // Assets/snow.png is copied next to the binary
        using var context = new OffscreenContext(1, 1);
        TextureManager.Instance.Initialize();
        snow = new SnowstormParticleSystem(5000, new Vector3(0, 0, 0), new Vector3(10, 10, 10));
        for (int i = 0; i < 60 * 10; i++) snow.Update(1 / 60f); // ten seconds: births and deaths balance
    }

    [Benchmark]
    public int SnowstormUpdate()
    {
        snow.Update(1 / 60f);
        return snow.ParticleCount;
    }
}
