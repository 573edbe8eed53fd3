using GameFramework.Imaging;
using Tests.Support;

namespace Tests.Framework;

/// <summary>The real window (GLX under X) must show the same frame as the offscreen host.</summary>
public class WindowTests
{
    [Test]
    public void WindowFrameEqualsOffscreenFrame()
    {
        if (string.IsNullOrEmpty(Environment.GetEnvironmentVariable("DISPLAY")))
            Assert.Ignore("no X display (DISPLAY is not set): the window test runs under Xvfb, as .ci/run does");
        string shot = Path.Combine(TestContext.CurrentContext.WorkDirectory, "window-primitives-sample.png");
        var result = Cli.Run("window", "primitives-sample", "--frames", "3", "--screenshot", shot);
        Assert.That(result.ExitCode, Is.Zero, result.Stderr);
        var window = Png.Read(shot);
        Assert.That((window.Width, window.Height), Is.EqualTo((800, 600)), "the book's 800x600 client area");
        var offscreen = TestRender.Frame("primitives-sample", 3, 800, 600);
        GoldenComparer.AssertMatches("window-vs-offscreen", 3, window, WriteTemp(offscreen));
    }

    static string WriteTemp(RgbaImage image)
    {
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, "offscreen-primitives-sample-3.png");
        Png.Write(path, image);
        return path;
    }
}
