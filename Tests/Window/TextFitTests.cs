using GameApplication;
using GameApplication.Overlay;
using GameApplication.WindowExtras;
using GameFramework;
using GameFramework.Imaging;
using GameHosting;
using OpenTK.Graphics.OpenGL;

namespace Tests.Window;

/// <summary>
/// The overlay's text fits the window: the help, the status line and the browser are laid out for the window's
/// width and drawn into a framebuffer twice as wide, where any text past the window's right edge would show;
/// no word is cut (a word of a laid-out line is a word of the text, or a whole word before "...").
/// </summary>
public class TextFitTests
{
    const int H = 600;
    static readonly HostStatus Status = new(1234, 59.6, Paused: true, SlowMotion: true, "student: box-demo  F6: reference  diff 12.34 %", "42",
        [new("FAIL  rubric at frames 0, 30: 1/2 items", false), new("- FAIL  culled: 20133 px drawn in frame 30 against 20133 in frame 0", false),
         new("frame 30: 87.431% of pixels match the reference (shown only: the rubric judges)", null)]);

    /// <summary>The help's source line: a path longer than the narrowest window's line.</summary>
    static string Source(SceneInfo scene)
    {
        var type = scene.Create().GetType();
        return SceneSource.Name(SceneSource.Locate(type), type);
    }

    static IEnumerable<TestCaseData> Layouts()
    {
        foreach (int w in new[] { 500, 800, 1280 })
        {
            yield return new TestCaseData(w, "help").SetName($"HelpFitsAt{w}px");
            yield return new TestCaseData(w, "status").SetName($"StatusLineFitsAt{w}px");
            yield return new TestCaseData(w, "browser").SetName($"BrowserFitsAt{w}px");
        }
    }

    /// <summary>The lines laid out for <paramref name="columns"/>, and the same text unbroken.</summary>
    static (IReadOnlyList<OverlayLine> Lines, IReadOnlyList<OverlayLine> Whole) Layout(string what, int columns)
    {
        var scene = SceneCatalog.Find("mr-roboto");
        switch (what)
        {
            case "help":
                return (HelpScreen.Lines(scene, "15/163", Status, HostControls.KeyTable, columns, Source(scene)),
                        HelpScreen.Lines(scene, "15/163", Status, HostControls.KeyTable, 100_000, Source(scene)));
            case "status":
                const string notice = "F10: set $VISUAL or $EDITOR (e.g. export EDITOR=nano) to open GameApplication/Chapters/C05_Transformations/MrRoboto.cs:120";
                return (WindowOverlay.StatusLines(Status, notice, columns), WindowOverlay.StatusLines(Status, notice, 100_000));
            default:
                var browser = new SceneBrowser(SceneCatalog.All);
                browser.Open(SceneCatalog.IndexOf(scene));
                return (browser.Lines(40, columns, GameApplication.Cli.GalleryCommand.ChapterTitles), browser.Lines(1000, 100_000, GameApplication.Cli.GalleryCommand.ChapterTitles));
        }
    }

    [TestCaseSource(nameof(Layouts))]
    public void TheTextIsDrawnInsideTheWindowWithWholeWords(int width, string what)
    {
        using var context = new OffscreenContext(2 * width, H);
        using var overlay = new OverlayText();
        var (lines, whole) = Layout(what, overlay.Columns(width));
        GL.ClearColor(0f, 0f, 0f, 1f);
        GL.Clear(ClearBufferMask.ColorBufferBit);
        overlay.Draw(lines, 2 * width, H);
        GLCheck.ThrowIfError("drawing the overlay");
        var image = context.ReadPixels();
        int right = RightmostLitColumn(image);
        TestContext.Out.WriteLine($"{what} at {width} px: {lines.Count} lines, text drawn up to x = {right}");
        Assert.That(right, Is.GreaterThan(width / 4), "some text was drawn");
        Assert.That(right, Is.LessThan(width), $"the {what} text runs past the {width} px window");

        AssertWholeWords(lines, whole);
    }

    /// <summary>
    /// Every word of <paramref name="lines"/> is a word of <paramref name="whole"/>, or a whole word before "..." at a
    /// line's end, or a word longer than a line broken visibly: its pieces end in '/' (or another separator) or in an
    /// added '-', and joined with the next line's first word they make the word again.
    /// </summary>
    static void AssertWholeWords(IReadOnlyList<OverlayLine> lines, IReadOnlyList<OverlayLine> whole)
    {
        var words = whole.SelectMany(l => l.Text.Split(' ', StringSplitOptions.RemoveEmptyEntries)).ToHashSet();
        string pending = "";
        foreach (var line in lines)
        {
            var lineWords = line.Text.Split(' ', StringSplitOptions.RemoveEmptyEntries);
            for (int i = 0; i < lineWords.Length; i++)
            {
                string word = pending + lineWords[i];
                bool continued = pending.Length > 0;
                pending = "";
                if (words.Contains(word)) continue;
                bool last = i == lineWords.Length - 1 && line.Text.EndsWith(lineWords[i], StringComparison.Ordinal);
                if (last && word.EndsWith("...", StringComparison.Ordinal) && words.Contains(word[..^3])) continue;
                if (last && word.Length > 1 && word[^1] is '-' or '/' or '\\' or '_' or '.' or ':' && words.Any(w => w.StartsWith(word.TrimEnd('-'), StringComparison.Ordinal)))
                {
                    pending = word[^1] == '-' && !words.Any(w => w.StartsWith(word, StringComparison.Ordinal)) ? word[..^1] : word;
                    continue;
                }
                Assert.Fail($"'{lineWords[i]}' in \"{line.Text}\" is a cut word{(continued ? " (continuing the line before)" : "")}");
            }
        }
        Assert.That(pending, Is.Empty, "a broken word goes on on the next line");
    }

    [TestCase(500)]
    [TestCase(800)]
    [TestCase(1280)]
    public void TheHelpFitsTheWindowsHeightToo(int width)
    {
        var scene = SceneCatalog.Find("mr-roboto");
        using var overlay = new OverlayText();
        var lines = WindowOverlay.FitHeight(overlay, columns => HelpScreen.Lines(scene, "15/163", Status, HostControls.KeyTable, columns, Source(scene)), width, H);
        TestContext.Out.WriteLine($"help at {width}x{H}: {lines.Count} lines at scale {overlay.Scale}, {overlay.Rows(H)} fit");
        Assert.That(lines.Count, Is.LessThanOrEqualTo(overlay.Rows(H)), "every line of the help is on screen");
        Assert.That(lines.Max(l => l.Text.Length), Is.LessThanOrEqualTo(overlay.Columns(width)));
        using var tall = new OverlayText();
        WindowOverlay.FitHeight(tall, columns => HelpScreen.Lines(scene, "15/163", Status, HostControls.KeyTable, columns, Source(scene)), width, 1024);
        if (width >= 800) Assert.That(tall.Scale, Is.EqualTo(2), "a window of 1024 px keeps the large font");
    }

    [Test]
    public void AWordLongerThanALineIsBrokenVisiblyAndNothingIsLost()
    {
        const string path = "GameApplication/Chapters/C05_Transformations/MrRoboto.cs:120";
        var pieces = HelpScreen.Wrap($"source: {path} (its Render)", 24).ToList();
        Assert.That(pieces, Has.All.Length.LessThanOrEqualTo(24));
        Assert.That(pieces, Is.EqualTo(new[] { "source:", "GameApplication/", "Chapters/", "C05_Transformations/", "MrRoboto.cs:120 (its", "Render)" }),
            "a path breaks after a folder's '/'");
        AssertWholeWords(pieces.Select(OverlayLine.Plain).ToList(), [OverlayLine.Plain($"source: {path} (its Render)")]);

        const string word = "Supercalifragilisticexpialidocious";
        var hyphenated = HelpScreen.Wrap(word, 10).ToList();
        Assert.That(hyphenated, Is.EqualTo(new[] { "Supercali-", "fragilist-", "icexpiali-", "docious" }), "no separator: a hyphen marks each break");
        Assert.That(string.Concat(hyphenated.Select(p => p.TrimEnd('-'))), Is.EqualTo(word), "nothing lost");
        Assert.That(HelpScreen.Abbreviate(word, 10), Is.EqualTo("Superca..."), "an abbreviated first word ends in '...'");
        Assert.That(HelpScreen.Wrap("a/b", 1).ToList(), Is.EqualTo(new[] { "a", "/", "b" }), "one column: a character a line");
    }

    [Test]
    public void AnAbbreviationEndsAtAWord()
    {
        Assert.That(HelpScreen.Abbreviate("mr-roboto  Mr.Roboto walking", 24), Is.EqualTo("mr-roboto  Mr.Roboto..."));
        Assert.That(HelpScreen.Abbreviate("short", 24), Is.EqualTo("short"));
        // Wide: what the key does wrapped under itself; narrow: the keys on a line of their own.
        Assert.That(HelpScreen.KeyRow("F8", "go to frame: type its number, Enter", 45).ToList(),
            Is.EqualTo(new[] { "  F8" + new string(' ', 21) + "go to frame: type", new string(' ', 25) + "its number, Enter" }));
        Assert.That(HelpScreen.KeyRow("F8", "go to frame: type its number, Enter", 30).ToList(),
            Is.EqualTo(new[] { "  F8", "    go to frame: type its", "    number, Enter" }));
    }

    static int RightmostLitColumn(RgbaImage image)
    {
        int right = -1;
        for (int y = 0; y < image.Height; y++)
            for (int x = image.Width - 1; x > right; x--)
            {
                int i = (y * image.Width + x) * 4;
                if (image.Pixels[i] + image.Pixels[i + 1] + image.Pixels[i + 2] > 0) { right = x; break; }
            }
        return right;
    }
}

/// <summary>F12 says on screen where the screenshot went, for a few seconds.</summary>
public class ScreenshotNoticeTests
{
    [Test]
    public void TheSavedPathIsShownUnderTheStatusThenGoes()
    {
        string folder = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"shot-{Environment.ProcessId}");
        Directory.CreateDirectory(folder);
        using var context = new OffscreenContext(64, 48);
        var screenshot = new Screenshot();
        screenshot.Request("clear-window", folder);
        Assert.That(screenshot.Notice, Is.Null, "nothing saved yet");
        screenshot.SaveIfRequested(64, 48);
        string saved = Directory.GetFiles(folder, "screenshot-clear-window-*.png").Single();
        Assert.That(screenshot.Notice, Is.EqualTo($"saved {saved}"));
        var lines = WindowOverlay.StatusLines(new HostStatus(3, 60, Paused: false, SlowMotion: false), screenshot.Notice, 1000);
        Assert.That(lines.Select(l => l.Text), Is.EqualTo(new[] { $"saved {saved}" }), "shown on screen even when the status line is not");
        for (int i = 0; i < Screenshot.NoticeFrames; i++) screenshot.CountFrame();
        Assert.That(screenshot.Notice, Is.Null, "gone after its frames");
        Directory.Delete(folder, recursive: true);
    }
}
