using GameApplication;
using GameApplication.Cli;
using GameFramework.Hosting;
using GameFramework.Imaging;
using Tests.Support;

namespace Tests.Tools;

/// <summary>
/// `render` encodes and writes the PNGs on the thread pool while it renders the next scene. The files must be
/// byte for byte what a plain serial render-then-write gives, and the printed list must stay in catalogue order.
/// </summary>
public class RenderPipelineTests
{
    [Test]
    public void Render_writes_the_same_bytes_as_a_serial_render_in_catalogue_order()
    {
        var scenes = SceneCatalog.All.Take(6).ToList();
        string outDir = Path.Combine(TestContext.CurrentContext.WorkDirectory, "pipeline-render");
        if (Directory.Exists(outDir)) Directory.Delete(outDir, recursive: true);
        var result = Cli.Run(["render", .. scenes.Select(s => s.Id), "--size", "160x120", "--out", outDir]);
        Assert.That(result.ExitCode, Is.Zero, result.Stderr);

        var expectedPaths = new List<string>();
        foreach (var scene in scenes)
            foreach (var (frame, image) in OffscreenHost.Render(scene.Create, scene.GoldenFrames, 160, 120, scene.Script))
            {
                string path = Path.Combine(outDir, scene.Id, $"frame-{frame}.png");
                expectedPaths.Add(path);
                Assert.That(File.ReadAllBytes(path), Is.EqualTo(Png.Encode(image)), $"{path}: same bytes as encoding the serial render");
            }
        Assert.That(result.Stdout.Split('\n').Select(l => l.Trim()).Where(l => l.EndsWith(".png")), Is.EqualTo(expectedPaths), "printed in catalogue order");
    }

    [Test]
    public void The_pipeline_reports_in_the_order_given_whatever_order_the_writes_finish()
    {
        string dir = Path.Combine(TestContext.CurrentContext.WorkDirectory, "pipeline-order");
        var reported = new List<string>();
        var pipeline = new PngPipeline(reported.Add, maxPending: 3);
        var big = new RgbaImage(800, 600);
        new Random(3).NextBytes(big.Pixels); // slow to encode: finishes after the small ones given later
        var paths = Enumerable.Range(0, 8).Select(i => Path.Combine(dir, $"{i}.png")).ToList();
        for (int i = 0; i < paths.Count; i++) pipeline.Add(paths[i], i % 4 == 0 ? big : new RgbaImage(2, 2));
        pipeline.Drain();
        Assert.That(reported, Is.EqualTo(paths));
        Assert.That(paths.All(File.Exists), Is.True);
    }

    [Test]
    public void A_write_that_fails_is_the_callers_user_error()
    {
        string file = Path.Combine(TestContext.CurrentContext.WorkDirectory, "pipeline-a-file");
        File.WriteAllText(file, "not a folder");
        var pipeline = new PngPipeline(_ => { }, maxPending: 4);
        Assert.That(() => { pipeline.Add(Path.Combine(file, "x.png"), new RgbaImage(2, 2)); pipeline.Drain(); },
            Throws.InstanceOf<IOException>().With.Message.Contains("pipeline-a-file"));
    }
}
