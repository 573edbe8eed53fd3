using GameApplication;
using GameApplication.Overlay;
using GameFramework;
using GameFramework.Imaging;
using GameHosting;
using OpenTK.Input;

namespace Tests.Window;

/// <summary>
/// The scene browser's previews (each scene's first golden, small, in its row) and its mouse: the wheel scrolls,
/// a click opens the row's scene; F8/F9 open the highlighted scene on the timeline. Mouse events are fed into the
/// window's queue as the window's MouseDown and MouseWheel events deliver them.
/// </summary>
// The window runs its scene in this process with the process's one texture and mesh manager: it runs alone.
[NonParallelizable]
public class BrowserPreviewTests
{
    [Test]
    public void EveryRowWithAGoldenHasItsFirstGoldenAsPreviewAndNoGoldensNoPreview()
    {
        string goldens = Path.Combine(TestContext.CurrentContext.TestDirectory, "..", "..", "..", "Goldens");
        Assert.That(GoldenPreviews.Find(TestContext.CurrentContext.TestDirectory), Is.EqualTo(Path.GetFullPath(goldens)), "found above the application");
        var browser = new SceneBrowser(SceneCatalog.All, s => GoldenPreviews.FirstGolden(s, goldens));
        browser.Open(0);
        var rows = browser.Lines(1000, 200, GameApplication.Cli.GalleryCommand.ChapterTitles).Where(l => l.Choice != null).ToList();
        Assert.That(rows, Has.Count.EqualTo(SceneCatalog.All.Count));
        foreach (var row in rows)
        {
            var scene = SceneCatalog.All[row.Choice!.Value];
            Assert.That(row.Text, Does.Contain(scene.Id));
            Assert.That(row.Preview, Is.EqualTo(Path.Combine(goldens, scene.Id, $"frame-{scene.GoldenFrames[0]}.png")), scene.Id);
            Assert.That(File.Exists(row.Preview), Is.True);
        }
        string empty = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"no-goldens-{Environment.ProcessId}");
        Directory.CreateDirectory(empty);
        Assert.That(GoldenPreviews.FirstGolden(SceneCatalog.All[0], empty), Is.Null, "no golden file: no preview");
        string notPng = Path.Combine(empty, "broken.png");
        File.WriteAllText(notPng, "not a PNG");
        Assert.That(GoldenPreviews.Thumbnail(notPng, 24, 18), Is.Null, "an unreadable file: no preview, no error");
    }

    /// <summary>Renders the scene and the overlay (as a frame of the window does) and reads the window back.</summary>
    static RgbaImage Frame(MainGameWindow window)
    {
        window.RenderGame();
        window.DrawOverlay();
        GLCheck.ThrowIfError("the browser over the scene");
        return FrameCapture.Read(window.ClientSize.Width, window.ClientSize.Height);
    }

    [Test]
    public void PreviewsAreDrawnInTheRowsAndTheWheelAndAClickChoose()
    {
        using var window = TestWindow.Open("primitives-sample");
        try
        {
            TestWindow.Tap(window, Key.F2);
            Assert.That(window.Navigator.Browsing, Is.True);
            RgbaImage shot = null!;
            // The previews are read on a thread of their own: frames go on until they are all there (at most a minute).
            shot = Frame(window);
            for (int i = 0; i < 1200 && window.Overlay.PreviewsPending > 0; i++) { Thread.Sleep(50); shot = Frame(window); }
            Assert.That(window.Overlay.PreviewsPending, Is.Zero, "the previews were read");
            shot = Frame(window);
            string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, "browser-previews.png");
            GameHosting.Imaging.PngWriter.Write(path, shot);
            TestContext.AddTestAttachment(path, "the browser with its previews");

            // Each shown row's preview is on screen, pixel for pixel, at the row's blank columns.
            var shown = window.Overlay.Shown;
            using var overlay = new OverlayText();
            int h = (OverlayText.LineHeight - 1) * overlay.Scale, w = h * 4 / 3, checkedRows = 0;
            for (int row = 0; row < shown.Count; row++)
            {
                if (shown[row].Preview is not { } preview) continue;
                var thumb = GoldenPreviews.Thumbnail(preview, w, h)!;
                int x0 = 2 * overlay.Margin + OverlayText.PreviewColumn * OverlayText.CharWidth * overlay.Scale, y0 = window.Overlay.LineTop(row);
                for (int y = 0; y < h; y++)
                    for (int x = 0; x < w; x++)
                        Assert.That(shot[x0 + x, y0 + y], Is.EqualTo(thumb[x, y]), $"row {row} ({shown[row].Text.Trim()}): preview pixel ({x},{y})");
                checkedRows++;
            }
            Assert.That(checkedRows, Is.GreaterThan(10), "rows with previews on screen");

            // The wheel: two notches towards the user move the highlight six rows down.
            int cursor = window.Navigator.Browser.Cursor;
            window.Input.Wheel(-2);
            window.Tick(0);
            Assert.That(window.Navigator.Browser.Cursor, Is.EqualTo(cursor + 2 * GameApplication.WindowExtras.HostControls.WheelRows));

            // A click on a row opens its scene.
            Frame(window);
            shown = window.Overlay.Shown;
            int target = Enumerable.Range(0, shown.Count).Last(r => shown[r].Choice != null);
            int chosen = shown[target].Choice!.Value;
            Assert.That(chosen, Is.Not.EqualTo(window.Navigator.Index));
            window.Input.Click(40, window.Overlay.LineTop(target) + 5);
            window.Tick(0);
            Assert.That((window.Navigator.Browsing, window.Navigator.Index, window.Loop!.Frame), Is.EqualTo((false, chosen, 0)), "the clicked row's scene, from frame 0");

            // A click outside every row chooses nothing.
            TestWindow.Tap(window, Key.F2);
            Frame(window);
            window.Input.Click(window.ClientSize.Width - 2, window.ClientSize.Height - 2);
            window.Tick(0);
            Assert.That((window.Navigator.Browsing, window.Navigator.Index), Is.EqualTo((true, chosen)));

            // F9 opens the highlighted scene at its next golden frame after 0.
            foreach (char c in "snow") window.Input.Type(c);
            TestWindow.Tap(window, Key.F9);
            var snow = SceneCatalog.Find("snow");
            Assert.That((window.Navigator.Browsing, window.Navigator.Scene.Id), Is.EqualTo((false, "snow")));
            Assert.That(window.Loop!.Frame, Is.EqualTo(snow.GoldenFrames.Where(g => g > 0).Min()));
        }
        finally
        {
            window.StopScene();
        }
    }
}
