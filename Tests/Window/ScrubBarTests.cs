using System.Drawing;
using GameApplication;
using GameApplication.Overlay;
using GameFramework.Imaging;
using GameHosting;
using GameHosting.Imaging;
using OpenTK.Input;
using Tests.Support;

namespace Tests.Window;

/// <summary>
/// The scrub bar in a real window: the golden ticks and the current frame's marker are where <see cref="ScrubBar"/>'s
/// layout puts them, measured in the window's pixels; and the bar is overlay, so the window's frame N after a jump
/// or a step back is still the offscreen frame N.
/// </summary>
[NonParallelizable] // a window in this process, with the process's one texture manager (see TimelineTests)
public class ScrubBarTests
{
    [TestCase(0, 0)]
    [TestCase(59, 60)]
    [TestCase(60, 60)]
    [TestCase(61, 120)]
    public void TheBarSpansWholeSecondsToTheLastGoldenFrame(int lastGolden, int span) =>
        Assert.That(ScrubBar.Span([0, lastGolden], 0), Is.EqualTo(Math.Max(60, span)));

    [Test]
    public void TheBarGrowsWithAFrameBeyondTheGoldens()
    {
        Assert.That(ScrubBar.Span([0, 42, 90], 200), Is.EqualTo(240));
        var bar = ScrubBar.Bar(800);
        Assert.That((ScrubBar.X(0, 240, bar), ScrubBar.X(240, 240, bar) + ScrubBar.TickWidth), Is.EqualTo((bar.Left, bar.Right)),
            "frame 0 at the left edge, the span's end at the right");
    }

    [TestCase(800, 120)]
    [TestCase(500, 120)]
    [TestCase(1280, 600)]
    public void AClickOnATickGoesToItsFrame(int width, int span)
    {
        var bar = ScrubBar.Bar(width);
        int[] goldens = [0, span];
        for (int frame = 0; frame <= span; frame++)
            Assert.That(ScrubBar.FrameAt(ScrubBar.X(frame, span, bar), bar.Top + 1, goldens, 0, width), Is.EqualTo(frame));
        Assert.That(ScrubBar.FrameAt(bar.Left, bar.Bottom + ScrubBar.MarkerOverhang, goldens, 0, width), Is.Null, "below the bar");
        Assert.That(ScrubBar.FrameAt(bar.Right, bar.Top, goldens, 0, width), Is.Null, "right of the bar");
    }

    /// <summary>The left columns of the runs of <paramref name="color"/> along row <paramref name="y"/>.</summary>
    static List<int> RunsOf(RgbaImage image, int y, Color color)
    {
        var starts = new List<int>();
        bool inside = false;
        for (int x = 0; x < image.Width; x++)
        {
            int i = (y * image.Width + x) * 4;
            bool match = image.Pixels[i] == color.R && image.Pixels[i + 1] == color.G && image.Pixels[i + 2] == color.B;
            if (match && !inside) starts.Add(x);
            inside = match;
        }
        return starts;
    }

    static void Tap(MainGameWindow window, Key key)
    {
        window.Input.Press(key);
        window.Input.Release(key);
        window.Tick(0);
    }

    [Test]
    public void TicksAndMarkerStandWhereTheLayoutPutsThemAndTheFrameIsTheOffscreenOne()
    {
        TestWindow.RequireDisplay();
        const string sceneId = "mr-roboto";
        var scene = SceneCatalog.Find(sceneId);
        int[] goldens = scene.GoldenFrames;
        int last = goldens.Max();
        string Offscreen(int frame)
        {
            string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"scrubbar-offscreen-{sceneId}-{frame}.png");
            PngWriter.Write(path, TestRender.Frame(sceneId, frame, MainGameWindow.DefaultWidth, MainGameWindow.DefaultHeight));
            return path;
        }
        string atLast = Offscreen(last), beforeLast = Offscreen(last - 1);

        using var window = TestWindow.OpenLikeOffscreen(scene);
        try
        {
            int w = window.ClientSize.Width, h = window.ClientSize.Height;
            var bar = ScrubBar.Bar(w);
            int span = ScrubBar.Span(goldens, last);

            void Check(int frame, string expected, string what)
            {
                Assert.That(window.Loop!.Frame, Is.EqualTo(frame), what);
                window.RenderGame();
                var game = FrameCapture.Read(w, h);
                GoldenComparer.AssertMatches($"scrubbar-{what.Replace(' ', '-')}-{sceneId}", frame, game, expected);
                window.DrawOverlay();
                var shown = FrameCapture.Read(w, h);
                window.SwapBuffers();

                int marker = ScrubBar.X(frame, span, bar);
                // Above the bar only the marker's overhang is drawn; inside it, the ticks not under the marker.
                Assert.That(RunsOf(shown, bar.Top - 1, ScrubBar.Marker), Is.EqualTo(new[] { marker }), $"{what}: the marker of frame {frame}");
                var ticks = goldens.Select(g => ScrubBar.X(g, span, bar))
                    .Where(x => x + ScrubBar.TickWidth <= marker || x >= marker + ScrubBar.TickWidth).Order().ToArray();
                Assert.That(RunsOf(shown, bar.Top + bar.Height / 2, ScrubBar.GoldenTick), Is.EqualTo(ticks), $"{what}: the golden ticks");
                Assert.That(RunsOf(shown, bar.Top + bar.Height / 2, ScrubBar.Track), Has.Count.GreaterThan(0), $"{what}: the unplayed track");
                Assert.That(game.Pixels, Is.Not.EqualTo(shown.Pixels), "the bar is drawn over the frame, after it was taken");
            }

            // Two F9s: past frame 0 to the golden frames 42 and 90 (the last), the scene paused, the bar up.
            Tap(window, Key.F9);
            Tap(window, Key.F9);
            Check(last, atLast, "golden jump");
            Tap(window, Key.Comma);
            Check(last - 1, beforeLast, "step back");

            // A click on the bar goes to the frame under it; the scene does not see the click as its own.
            window.Input.Click(ScrubBar.X(42, span, bar), bar.Top + bar.Height / 2);
            window.Tick(0);
            Assert.That((window.Loop!.Frame, window.Loop.Paused), Is.EqualTo((42, true)), "a click on the tick of frame 42");
            window.Input.Click(ScrubBar.X(60, span, bar), bar.Bottom + 20);
            window.Tick(0);
            Assert.That(window.Loop.Frame, Is.EqualTo(42), "a click below the bar is the scene's");
        }
        finally
        {
            window.StopScene();
        }
    }
}
