using System.Globalization;
using GameApplication.Cli;
using GameFramework.Imaging;
using Tests.Support;
using GameHosting.Imaging;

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
    public void The_command_prints_both_frames_with_ratios_statistics_and_a_chart()
    {
        string chart = Path.Combine(TestContext.CurrentContext.WorkDirectory, "bench-chart.png");
        File.Delete(chart);
        var result = Cli.RunInProcess("bench", "--triangles", "200", "--triangles", "2000", "--seconds", "0.005", "--rounds", "2",
            "--size", "32x32", "--chart", chart);
        Assert.That(result.ExitCode, Is.EqualTo(0), result.Stderr);
        var rows = result.Stdout.Split('\n').Where(l => l.StartsWith("| ", StringComparison.Ordinal)).ToList();
        const string Cell = @"[0-9.]+ ±[0-9]+%";
        Assert.Multiple(() =>
        {
            Assert.That(rows[0], Is.EqualTo("| triangles | frame | immediate mode | vertex arrays | VBO | arrays/immediate | VBO/immediate |"));
            Assert.That(rows[1], Does.Match($@"^\| 200 \| full frame \| {Cell} \| {Cell} \| {Cell} \| [0-9.]+× \| [0-9.]+× \|$"));
            Assert.That(rows[2], Does.StartWith("| 200 | vertex path (culled) | "));
            Assert.That(rows[3], Does.StartWith("| 2,000 | full frame | "));
            Assert.That(rows[4], Does.StartWith("| 2,000 | vertex path (culled) | "));
            Assert.That(rows, Has.Some.EqualTo("| 2,000 | vertex path (culled) | VBO | 6,000 | " +
                $"{BenchCommand.CountOnce(BenchMesh.Create(2_000), BenchCommand.Method.Vbo, 32, 32).VertexShaderInvocations.ToString("N0", CultureInfo.InvariantCulture)} | 2,000 | 0 |"));
        });
        var reversed = Cli.RunInProcess("bench", "--triangles", "200", "--seconds", "0.005", "--rounds", "2", "--size", "32x32", "--reverse");
        Assert.That(reversed.ExitCode, Is.EqualTo(0), reversed.Stderr);
        Assert.That(reversed.Stdout, Does.Contain("in reverse order").And.Contain("| 200 | full frame | ").And.Contain("| 200 | vertex path (culled) | "),
            "reversed, the cells are still printed in table order");
        var image = Png.Read(chart);
        Assert.That((image.Width, image.Height), Is.EqualTo((BenchChart.Width, BenchChart.Height)));
        Assert.That(image.Pixels.Chunk(4).Count(p => p[2] > 150 && p[0] < 80), Is.GreaterThan(100), "the VBO bars (blue) are drawn");
    }

    /// <summary>
    /// What the vertex-path frame is for: every method still sends and transforms the same vertices as in the
    /// full frame, but with both faces culled no fragment is shaded; a 1x1 viewport still rasterises a little.
    /// </summary>
    [Test]
    public void The_culled_frame_keeps_the_vertex_work_and_drops_the_fill_work()
    {
        var mesh = BenchMesh.Create(2_000);
        foreach (var method in Enum.GetValues<BenchCommand.Method>())
        {
            var full = BenchCommand.CountOnce(mesh, method, 64, 48);
            var culled = BenchCommand.CountOnce(mesh, method, 64, 48, BenchCommand.VertexPath.Cull);
            var tiny = BenchCommand.CountOnce(mesh, method, 64, 48, BenchCommand.VertexPath.Viewport);
            Assert.Multiple(() =>
            {
                Assert.That(full.VerticesSubmitted, Is.EqualTo(6_000), $"{method}: 3 corners per triangle");
                Assert.That(culled with { FragmentShaderInvocations = 0 }, Is.EqualTo(full with { FragmentShaderInvocations = 0 }), $"{method}: same vertex work");
                Assert.That(full.FragmentShaderInvocations, Is.GreaterThanOrEqualTo(64 * 48), $"{method}: the dome fills the frame");
                Assert.That(culled.FragmentShaderInvocations, Is.Zero, $"{method}: culled, nothing rasterised");
                Assert.That(tiny.FragmentShaderInvocations, Is.InRange(1, 64), $"{method}: 1x1 viewport, one pixel's block");
            });
            if (method == BenchCommand.Method.Immediate)
                Assert.That(full.VertexShaderInvocations, Is.EqualTo(6_000), "immediate mode transforms every corner");
            else
                Assert.That(full.VertexShaderInvocations, Is.LessThan(6_000 / 2), $"{method}: indexed, shared vertices transformed once per batch");
        }
        Assert.That(BenchCommand.RenderOnce(mesh, BenchCommand.Method.Vbo, 8, 8, BenchCommand.VertexPath.Cull).Pixels.Chunk(4).Select(p => (p[0], p[1], p[2])).Distinct().Count(),
            Is.EqualTo(1), "a culled frame shows only the clear colour");
    }

    [Test]
    public void Bad_sizes_exit_2()
    {
        var result = Cli.RunInProcess("bench", "--triangles", "1");
        Assert.That(result.ExitCode, Is.EqualTo(2));
        Assert.That(result.Stderr.Split('\n')[0].Trim(), Is.EqualTo("error: --triangles 1 is outside 2..20000000"), "one line names the argument (a hint may follow)");
    }
}
