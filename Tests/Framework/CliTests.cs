using GameApplication;
using GameFramework.Imaging;
using Tests.Support;

namespace Tests.Framework;

public class CliTests
{
    static void AssertUserFacingError(Cli.Result result, int exitCode, string mentions)
    {
        Assert.Multiple(() =>
        {
            Assert.That(result.ExitCode, Is.EqualTo(exitCode), result.Stderr);
            Assert.That(result.Stderr, Does.Contain(mentions));
            Assert.That(result.Stderr, Does.Not.Contain("   at "), "no stack trace");
            Assert.That(result.Stderr.Trim().Split('\n'), Has.Length.LessThanOrEqualTo(2), "one line (plus a hint)");
        });
    }

    [Test]
    public void ListShowsEverySceneWithSection()
    {
        var result = Cli.RunInProcess("list");
        Assert.That(result.ExitCode, Is.Zero, result.Stderr);
        var lines = result.Stdout.TrimEnd().Split('\n');
        Assert.That(lines, Has.Length.EqualTo(SceneCatalog.All.Count));
        Assert.That(result.Stdout, Does.Contain("primitives-sample").And.Contain("1.4.9"));
    }

    [Test]
    public void RenderWritesThePngItPrints()
    {
        string outDir = Path.Combine(TestContext.CurrentContext.WorkDirectory, "cli-render");
        var result = Cli.RunInProcess("render", "primitives-sample", "--frame", "0", "--frame", "2", "--size", "160x120", "--out", outDir);
        Assert.That(result.ExitCode, Is.Zero, result.Stderr);
        var printed = result.Stdout.Trim().Split('\n').Select(l => l.Trim()).ToArray();
        Assert.That(printed, Is.EqualTo(new[] { Path.Combine(outDir, "primitives-sample", "frame-0.png"), Path.Combine(outDir, "primitives-sample", "frame-2.png") }));
        var image = Png.Read(printed[0]);
        Assert.That((image.Width, image.Height), Is.EqualTo((160, 120)));
        Assert.That(image.SameAs(TestRender.Frame("primitives-sample", 0, 160, 120)), Is.True, "the CLI renders what the host renders");
    }

    /// <summary>`render` writes fast PNGs unless asked for small ones (goldens); the pixels are the same.</summary>
    [Test]
    public void RenderCompressionChangesTheBytesNotThePixels()
    {
        string outDir = Path.Combine(TestContext.CurrentContext.WorkDirectory, "cli-render-compression");
        string Render(string compression)
        {
            var result = Cli.RunInProcess("render", "lighting-scene", "--frame", "0", "--out", Path.Combine(outDir, compression), "--compression", compression);
            Assert.That(result.ExitCode, Is.Zero, result.Stderr);
            return Path.Combine(outDir, compression, "lighting-scene", "frame-0.png");
        }
        string fast = Render("fast"), small = Render("small");
        Assert.Multiple(() =>
        {
            Assert.That(new FileInfo(small).Length, Is.LessThan(new FileInfo(fast).Length));
            Assert.That(Png.Read(small).SameAs(Png.Read(fast)), Is.True);
            Assert.That(Cli.RunInProcess("render", "lighting-scene", "--compression", "tiny").ExitCode, Is.EqualTo(2), "an unknown level is a usage error");
        });
    }

    [Test]
    public void UnknownSceneIsAUserError() => AssertUserFacingError(Cli.RunInProcess("render", "no-such-scene"), 2, "no-such-scene");

    [TestCase("0x0")]
    [TestCase("12")]
    [TestCase("-5x10")]
    public void BadSizeIsAUserError(string size) => AssertUserFacingError(Cli.RunInProcess("render", "clear-window", "--size", size), 2, size);

    [Test]
    public void UnwritableOutputIsAUserError()
    {
        string file = Path.Combine(TestContext.CurrentContext.WorkDirectory, "a-file");
        File.WriteAllText(file, "not a folder");
        AssertUserFacingError(Cli.RunInProcess("render", "clear-window", "--out", file), 2, "a-file");
    }

    [Test]
    public void UnknownOptionIsAUserError() => Assert.That(Cli.RunInProcess("render", "--bogus").ExitCode, Is.EqualTo(2));

    [Test]
    public void WindowWithoutDisplaySaysSo() =>
        AssertUserFacingError(Cli.Run(new Dictionary<string, string?> { ["DISPLAY"] = null }, "window", "clear-window", "--frames", "1", "--screenshot", "x.png"), 1, "DISPLAY");

    [Test]
    public void MissingOSMesaNamesThePackage() =>
        AssertUserFacingError(Cli.Run(new Dictionary<string, string?> { ["OPENGL1X_OSMESA"] = "libOSMesa-does-not-exist.so" }, "info"), 1, "libosmesa6");

    [Test]
    public void InfoPrintsTheRenderer()
    {
        var result = Cli.RunInProcess("info");
        Assert.That(result.ExitCode, Is.Zero, result.Stderr);
        Assert.That(result.Stdout, Does.Contain("renderer:").And.Contain("version:"));
        TestContext.Out.WriteLine(result.Stdout);
    }
}
