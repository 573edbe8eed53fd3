using GameApplication.Cli;
using GameFramework.Imaging;
using Tests.Support;

namespace Tests.Chapter10;

/// <summary>
/// The `bench` command's parts, kept tiny: the generated meshes have the asked-for size, and the three
/// methods it times draw exactly the same picture (so the numbers compare like with like). No timings
/// are asserted.
/// </summary>
public class BenchTests
{
    [TestCase(10_000)]
    [TestCase(100_000)]
    [TestCase(1_000_000)]
    public void Generated_meshes_have_exactly_the_table_sizes(int triangles)
    {
        var mesh = BenchMesh.Create(triangles);
        Assert.That(mesh.TriangleCount, Is.EqualTo(triangles));
        Assert.That(mesh.Indices.Max(), Is.EqualTo((uint)(mesh.Positions.Length / 3 - 1)), "every vertex used, none beyond");
    }

    [Test]
    public void Immediate_mode_vertex_arrays_and_vbo_draw_the_same_pixels()
    {
        var mesh = BenchMesh.Create(2_000);
        var immediate = BenchCommand.RenderOnce(mesh, BenchCommand.Method.Immediate, 64, 48);
        foreach (var method in new[] { BenchCommand.Method.VertexArrays, BenchCommand.Method.Vbo })
        {
            var diff = ImageDiff.Compare(immediate, BenchCommand.RenderOnce(mesh, method, 64, 48), channelTolerance: 0);
            Assert.That(diff.DifferingPixels, Is.Zero, $"{method}: {diff.Describe()}");
        }
        // The lit dome fills the middle; the corners outside the unit disc still show the dome (it spans the square).
        var (r, g, b, _) = immediate[32, 24];
        Assert.That(r, Is.GreaterThan(100), "lit by the default white light");
        Assert.That((r, g, b), Is.EqualTo((r, r, r)), "white light on the default grey material");
    }

    [Test]
    public void The_command_prints_a_table_row_per_size()
    {
        var result = Cli.Run("bench", "--triangles", "200", "--triangles", "2000", "--seconds", "0.01", "--size", "32x32");
        Assert.That(result.ExitCode, Is.EqualTo(0), result.Stderr);
        var rows = result.Stdout.Split('\n').Where(l => l.StartsWith("| ")).ToList();
        Assert.That(rows, Has.Count.EqualTo(3));
        Assert.That(rows[0], Is.EqualTo("| triangles | immediate mode | vertex arrays | VBO |"));
        Assert.That(rows[1], Does.StartWith("| 200 | ").And.Match(@"^\| 200 \| [0-9.]+ fps \| [0-9.]+ fps \| [0-9.]+ fps \|$"));
        Assert.That(rows[2], Does.StartWith("| 2,000 | "));
    }

    [Test]
    public void Bad_sizes_exit_2()
    {
        var result = Cli.Run("bench", "--triangles", "1");
        Assert.That(result.ExitCode, Is.EqualTo(2));
        Assert.That(result.Stderr.Trim(), Is.EqualTo("error: --triangles 1 is outside 2..20000000"));
    }
}
