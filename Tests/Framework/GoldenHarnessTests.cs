using GameFramework.Imaging;
using Tests.Support;
using GameHosting.Imaging;

namespace Tests.Framework;

/// <summary>The harness itself: a changed golden must fail, with the diff written and the re-bless command named.</summary>
public class GoldenHarnessTests
{
    [Test]
    public void AChangedGoldenFailsAndWritesTheDiff()
    {
        var actual = TestRender.Frame("primitives-sample", 0);
        var tampered = new RgbaImage(actual.Width, actual.Height, (byte[])actual.Pixels.Clone());
        for (int y = 100; y < 140; y++) for (int x = 100; x < 140; x++) tampered[x, y] = (255, 0, 0, 255);
        string golden = Path.Combine(TestContext.CurrentContext.WorkDirectory, "tampered-golden.png");
        PngWriter.Write(golden, tampered);

        // A report of its own, so the run's real failure page does not list this planted one.
        string report = Path.Combine(TestContext.CurrentContext.WorkDirectory, "harness-self-test");
        var failure = Assert.Throws<AssertionException>(() => GoldenComparer.AssertMatches("harness-self-test", 0, actual, golden, failureRoot: report))!;
        Assert.Multiple(() =>
        {
            Assert.That(failure.Message, Does.Contain("1600 of 120000 pixels differ"));
            Assert.That(failure.Message, Does.Contain("render harness-self-test --out Tests/Goldens --compression small"));
            foreach (var kind in new[] { "actual", "expected", "diff" })
                Assert.That(File.Exists(Path.Combine(report, $"harness-self-test-frame-0.{kind}.png")), Is.True, kind);
            Assert.That(File.ReadAllText(Path.Combine(report, "index.html")), Does.Contain("harness-self-test-frame-0"));
        });
    }

    [Test]
    public void AMissingGoldenFailsWithTheBlessCommand()
    {
        var actual = TestRender.Frame("clear-window", 0, 8, 8);
        var failure = Assert.Throws<AssertionException>(() => GoldenComparer.AssertMatches("clear-window", 0, actual, "no/such/golden.png",
            failureRoot: Path.Combine(TestContext.CurrentContext.WorkDirectory, "harness-self-test")))!;
        Assert.That(failure.Message, Does.Contain("dotnet run --project GameApplication -- render clear-window --out Tests/Goldens --compression small"));
    }

    /// <summary>`point` draws one pixel; 0.1 % of the frame (480 pixels) would let the cleared window pass as it.</summary>
    [Test]
    public void TheClearedWindowFailsTheOnePointGolden()
    {
        var cleared = TestRender.Frame("clear-window", 0, TestRender.GoldenWidth, TestRender.GoldenHeight);
        string golden = Path.Combine(GoldenComparer.GoldenRoot, "point", "frame-0.png");
        var failure = Assert.Throws<AssertionException>(() => GoldenComparer.AssertMatches("point", 0, cleared, golden,
            failureRoot: Path.Combine(TestContext.CurrentContext.WorkDirectory, "harness-self-test")))!;
        Assert.That(failure.Message, Does.Contain("1 of 480000 pixels differ").And.Contain("0 pixels)"));
    }
}
