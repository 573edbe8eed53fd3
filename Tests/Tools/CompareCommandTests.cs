using GameFramework.Imaging;
using GameHosting.Imaging;
using Tests.Support;

namespace Tests.Tools;

/// <summary>`compare`: the golden tests' comparer on the command line, as CI uses it for the Windows build's frames.</summary>
public class CompareCommandTests
{
    static string Work(string name) => Path.Combine(TestContext.CurrentContext.WorkDirectory, "compare-command", name);

    static string Write(string relative, RgbaImage image)
    {
        string path = Work(relative);
        Directory.CreateDirectory(Path.GetDirectoryName(path)!);
        PngWriter.Write(path, image);
        return path;
    }

    static RgbaImage Image(int changed, int delta)
    {
        var image = new RgbaImage(100, 100);
        for (int i = 0; i < changed; i++) image.Pixels[i * 4] = (byte)delta;
        for (int i = 3; i < image.Pixels.Length; i += 4) image.Pixels[i] = 255;
        return image;
    }

    [Test]
    public void OneChannelOffByOneFailsExactButPassesTheGoldenTolerance()
    {
        string a = Write("a/s/frame-0.png", Image(0, 0)), b = Write("b/s/frame-0.png", Image(1, 1));
        var exact = Cli.RunInProcess("compare", a, b, "--exact");
        var tolerant = Cli.RunInProcess("compare", a, b);
        Assert.Multiple(() =>
        {
            Assert.That(exact.ExitCode, Is.EqualTo(1), exact.Stdout);
            Assert.That(exact.Stdout, Does.Contain("DIFFER frame-0.png: 1 of 10000 pixels differ").And.Contain("0 of 1 images pass (exact"));
            Assert.That(tolerant.ExitCode, Is.Zero, tolerant.Stdout);
            Assert.That(tolerant.Stdout, Does.Contain("1 of 1 images pass (golden tolerance"));
        });
    }

    [Test]
    public void FoldersArePairedByPathAndEveryPairCounts()
    {
        Write("x/one/frame-0.png", Image(0, 0));
        Write("x/two/frame-5.png", Image(20, 200)); // 0.2 % of the pixels far off: beyond the tolerance too
        Write("y/one/frame-0.png", Image(0, 0));
        Write("y/two/frame-5.png", Image(0, 0));
        var result = Cli.RunInProcess("compare", Work("x"), Work("y"));
        Assert.Multiple(() =>
        {
            Assert.That(result.ExitCode, Is.EqualTo(1));
            Assert.That(result.Stdout, Does.Contain("equal  one/frame-0.png").And.Contain("DIFFER two/frame-5.png: 20 of 10000").And.Contain("1 of 2 images pass"));
        });
    }

    [Test]
    public void AFrameWithoutCounterpartIsAUserError()
    {
        Write("p/only/frame-0.png", Image(0, 0));
        Directory.CreateDirectory(Work("q"));
        var result = Cli.RunInProcess("compare", Work("p"), Work("q"));
        Assert.Multiple(() =>
        {
            Assert.That(result.ExitCode, Is.EqualTo(2));
            Assert.That(result.Stderr.Trim(), Does.StartWith("error: ").And.Contain("only").And.Contain("no such file"));
        });
    }
}
