using System.Drawing;
using GameApplication.Overlay;

namespace GameApplication.WindowExtras;

/// <summary>What the window draws in GL over the scene's frame: the scene browser, the help screen (F1), or the status line while paused, slowed or comparing.</summary>
internal sealed class WindowOverlay : IDisposable
{
    readonly OverlayText text = new();
    double fps;

    public bool ShowingHelp { get; set; }

    public double Fps => fps;

    /// <summary>Keeps a running average of the frame rate from each RenderFrame's time.</summary>
    public void CountFrame(double seconds)
    {
        if (seconds > 0) fps = fps == 0 ? 1 / seconds : fps * 0.9 + 0.1 / seconds;
    }

    /// <summary>The browser's lines as last drawn and the drawable's height then, for a click.</summary>
    (IReadOnlyList<OverlayLine> Lines, int Height) browserShown = ([], 0);

    public void Draw(SceneNavigator navigator, HostStatus status, string? notice, int w, int h)
    {
        browserShown = ([], 0);
        if (navigator.Browsing)
        {
            var lines = navigator.Browser.Lines(text.Rows(h), text.Columns(w), Cli.GalleryCommand.ChapterTitles);
            text.Draw(lines, w, h);
            browserShown = (lines, h);
        }
        else if (ShowingHelp)
            text.Draw(HelpScreen.Lines(navigator.Scene, navigator.Position, status, HostControls.KeyTable, text.Columns(w), navigator.SourceName), w, h);
        else if (StatusLines(status, notice, text.Columns(w)) is { Count: > 0 } lines)
            text.Draw(lines, w, h, atBottom: true);
    }

    /// <summary>The status line while paused, slowed, comparing or typing a frame number, wrapped; the comparison's verdict; the notice (F12, F10) under it.</summary>
    public static IReadOnlyList<OverlayLine> StatusLines(HostStatus status, string? notice, int columns)
    {
        var lines = new List<OverlayLine>();
        if (status.Paused || status.SlowMotion || status.Mode != null || status.TypedFrame != null)
            lines.AddRange(HelpScreen.Wrap(HelpScreen.StatusLine(status), columns).Select(l => new OverlayLine(l, Color.FromArgb(160, 255, 160))));
        foreach (var verdict in status.Verdict ?? [])
        {
            var colour = verdict.Passed switch { true => Color.FromArgb(90, 255, 90), false => Color.FromArgb(255, 110, 110), null => Color.FromArgb(200, 200, 200) };
            lines.AddRange(HelpScreen.Wrap(verdict.Text, columns).Select(l => new OverlayLine(l, colour)));
        }
        if (notice != null) lines.AddRange(HelpScreen.Wrap(notice, columns).Select(l => new OverlayLine(l, Color.FromArgb(255, 230, 90))));
        return lines;
    }

    /// <summary>What the browser line drawn at pixel (x, y) from the window's top-left chooses (a catalogue index), or null.</summary>
    public int? ChoiceAt(int x, int y) =>
        text.LineAt(browserShown.Lines, browserShown.Height, atBottom: false, x, y) is int row ? browserShown.Lines[row].Choice : null;

    /// <summary>The browser's lines as last drawn (what is on screen).</summary>
    public IReadOnlyList<OverlayLine> BrowserShown => browserShown.Lines;

    /// <summary>The exercise comparison's side-by-side and diff images.</summary>
    public void DrawImages(IReadOnlyList<(GameFramework.Imaging.RgbaImage Image, int X, int Y, float Scale)> images, int w, int h) =>
        text.DrawImages(images, w, h);

    public void Dispose() => text.Dispose();
}
