using System.Globalization;
using GameApplication;
using GameApplication.WindowExtras;
using GameFramework.Imaging;
using GameHosting;
using GameHosting.Imaging;
using OpenTK.Input;
using Tests.Support;

namespace Tests.Window;

/// <summary>
/// The window's timeline replays the scene from frame 0: after a jump to a typed frame, to a golden frame, or a
/// step back, the window shows the offscreen frame of that number; `window --frames 0` captures frame 0.
/// </summary>
// The window runs its scene in this process, with the process's one texture and mesh manager, which the
// offscreen fixtures on the other thread use too: it runs alone.
[NonParallelizable]
public class TimelineTests
{
    static MainGameWindow OpenWindow(string sceneId) => TestWindow.OpenLikeOffscreen(SceneCatalog.Find(sceneId));

    static void Tap(MainGameWindow window, Key key)
    {
        window.Input.Press(key);
        window.Input.Release(key);
        window.Tick(0);
    }

    /// <summary>
    /// The offscreen frames, written before the window opens: the offscreen host makes its own context current
    /// and shares the texture manager, so it must not run between the window's frames.
    /// </summary>
    static void RenderOffscreen(string sceneId, params int[] frames)
    {
        foreach (int frame in frames)
            PngWriter.Write(OffscreenPath(sceneId, frame), TestRender.Frame(sceneId, frame, MainGameWindow.DefaultWidth, MainGameWindow.DefaultHeight));
    }

    static string OffscreenPath(string sceneId, int frame) =>
        Path.Combine(TestContext.CurrentContext.WorkDirectory, $"timeline-offscreen-{sceneId}-{frame}.png");

    static void AssertShowsOffscreenFrame(MainGameWindow window, string sceneId, int frame, string what)
    {
        Assert.That(window.Loop!.Frame, Is.EqualTo(frame), what);
        window.RenderGame();
        GLCheck.ThrowIfError($"rendering frame {frame}");
        var shown = FrameCapture.Read(window.ClientSize.Width, window.ClientSize.Height);
        window.DrawOverlay();
        window.SwapBuffers();
        Assert.That((shown.Width, shown.Height), Is.EqualTo((MainGameWindow.DefaultWidth, MainGameWindow.DefaultHeight)));
        GoldenComparer.AssertMatches($"timeline-{what.Replace(' ', '-')}-{sceneId}", frame, shown, OffscreenPath(sceneId, frame));
    }

    [TestCase("mr-roboto", 42)]
    [TestCase("snow", 200)]
    public void AJumpAndAStepBackShowTheOffscreenFrames(string sceneId, int frame)
    {
        RenderOffscreen(sceneId, frame + 1, frame, frame - 1);
        using var window = OpenWindow(sceneId);
        try
        {
            for (int i = 0; i < 3; i++) Tap(window, Key.Period); // some frames played before the jump
            Tap(window, Key.F8);
            foreach (char c in (frame + 1).ToString(CultureInfo.InvariantCulture)) window.Input.Type(c);
            Tap(window, Key.Enter);
            AssertShowsOffscreenFrame(window, sceneId, frame + 1, "jump");
            Tap(window, Key.Comma);
            AssertShowsOffscreenFrame(window, sceneId, frame, "step back");
            Tap(window, Key.Comma);
            AssertShowsOffscreenFrame(window, sceneId, frame - 1, "second step back");
        }
        finally
        {
            window.StopScene();
        }
    }

    [Test]
    public void F9GoesThroughTheGoldenFrames()
    {
        const string sceneId = "mr-roboto";
        var goldens = SceneCatalog.Find(sceneId).GoldenFrames.Order().ToArray();
        Assert.That(goldens, Has.Length.GreaterThan(1));
        RenderOffscreen(sceneId, goldens);
        using var window = OpenWindow(sceneId);
        try
        {
            foreach (int golden in goldens.Where(g => g > 0))
            {
                Tap(window, Key.F9);
                AssertShowsOffscreenFrame(window, sceneId, golden, "golden");
            }
            Tap(window, Key.F9);
            Assert.That(window.Loop!.Frame, Is.EqualTo(goldens[0]), "after the last golden frame, the first again");
        }
        finally
        {
            window.StopScene();
        }
    }

    [Test]
    public void TypingAFrameNumberKeepsTheDigitsFromTheScene()
    {
        using var window = OpenWindow("mr-roboto");
        try
        {
            Tap(window, Key.F8);
            Assert.That(window.Timeline.Typing, Is.True);
            window.Input.Type('7');
            Tap(window, Key.BackSpace);
            window.Input.Type('9');
            Tap(window, Key.Escape);
            Assert.That((window.Timeline.Typing, window.IsExiting), Is.EqualTo((false, false)), "Escape cancels the typing, not the window");
        }
        finally
        {
            window.StopScene();
        }
    }

    [Test]
    public void FramesZeroCapturesTheRenderBeforeAnyUpdate()
    {
        if (string.IsNullOrEmpty(Environment.GetEnvironmentVariable("DISPLAY")))
            Assert.Ignore("no X display (DISPLAY is not set): the window test runs under Xvfb, as .ci/run does");
        string shot = Path.Combine(TestContext.CurrentContext.WorkDirectory, "window-frame0-mr-roboto.png");
        var result = Cli.Run("window", "mr-roboto", "--frames", "0", "--screenshot", shot);
        Assert.That(result.ExitCode, Is.Zero, result.Stderr);
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, "offscreen-frame0-mr-roboto.png");
        PngWriter.Write(path, TestRender.Frame("mr-roboto", 0, 800, 600));
        GoldenComparer.AssertMatches("window-frame0-mr-roboto", 0, Png.Read(shot), path);
        Assert.That(Png.Read(shot).Pixels, Is.Not.EqualTo(TestRender.Frame("mr-roboto", 42, 800, 600).Pixels), "frame 0 is not a later frame");
    }
}
