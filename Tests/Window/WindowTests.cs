using System.Globalization;
using GameFramework.Imaging;
using Tests.Support;
using GameHosting.Imaging;

namespace Tests.Window;

/// <summary>The real window (GLX under X) must show the same frame as the offscreen host.</summary>
public class WindowTests
{
    // The Sample, an animated scene, a lit one, a textured one with its UI, particles and an edge list.
    [TestCase("primitives-sample", 3)]
    [TestCase("mr-roboto", 42)]
    [TestCase("lighting-scene", 30)]
    [TestCase("textured-planes-ui", 5)]
    [TestCase("snow", 200)]
    [TestCase("outline-silhouette", 90)]
    // The stencil scenes: the window's visual has no stencil buffer (OpenTK 2.0 asks GLX for one only with stereo),
    // so the window draws them into a framebuffer object that has one.
    [TestCase("planar-shadows", 60)]
    [TestCase("shadow-volumes", 240)]
    [TestCase("planar-reflection", 60)]
    public void WindowFrameEqualsOffscreenFrame(string sceneId, int frames)
    {
        if (string.IsNullOrEmpty(Environment.GetEnvironmentVariable("DISPLAY")))
            Assert.Ignore("no X display (DISPLAY is not set): the window test runs under Xvfb, as .ci/run does");
        string shot = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"window-{sceneId}.png");
        var result = Cli.Run("window", sceneId, "--frames", frames.ToString(CultureInfo.InvariantCulture), "--screenshot", shot);
        Assert.That(result.ExitCode, Is.Zero, result.Stderr);
        var window = Png.Read(shot);
        Assert.That((window.Width, window.Height), Is.EqualTo((800, 600)), "the book's 800x600 client area");
        var offscreen = TestRender.Frame(sceneId, frames, 800, 600);
        GoldenComparer.AssertMatches($"window-vs-offscreen-{sceneId}", frames, window, WriteTemp(sceneId, frames, offscreen));
    }

    /// <summary>
    /// The accumulation buffer in the window: OpenTK 2.0 takes its SDL2 backend when libSDL2 is installed, and SDL2's
    /// window ignores the mode's accumulation bits, so motion blur's GL.Accum was an InvalidOperation. On the native
    /// X11 backend the GLX visual has a 16-bit accumulation buffer: the frame renders without a GL error and is
    /// blurred (it differs from the same frame drawn once). It is not yet equal to the offscreen frame: the smear is
    /// up to 23 levels brighter in the window (docs/benchmarks.md, "The motion-blur window frame").
    /// </summary>
    [TestCase(1), TestCase(20)]
    public void MotionBlurRendersWithTheAccumulationBufferInTheWindow(int frames)
    {
        if (string.IsNullOrEmpty(Environment.GetEnvironmentVariable("DISPLAY")))
            Assert.Ignore("no X display (DISPLAY is not set): the window test runs under Xvfb, as .ci/run does");
        string shot = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"window-motion-blur-{frames}.png");
        var result = Cli.Run("window", "motion-blur", "--frames", frames.ToString(CultureInfo.InvariantCulture), "--screenshot", shot);
        Assert.That(result.ExitCode, Is.Zero, result.Stderr);
        var window = Png.Read(shot);
        var sharp = TestRender.Frame("motion-blur-none", frames, 800, 600);
        var offscreenBlur = TestRender.Frame("motion-blur", frames, 800, 600);
        var fromSharp = ImageDiff.Compare(sharp, window);
        Assert.That(fromSharp.DifferingPixels, Is.GreaterThan(ImageDiff.Compare(sharp, offscreenBlur).DifferingPixels / 2),
            "the window's frame is blurred like the offscreen one, not the sharp ball");
    }

    static string WriteTemp(string sceneId, int frame, RgbaImage image)
    {
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"offscreen-{sceneId}-{frame}.png");
        PngWriter.Write(path, image);
        return path;
    }
}
