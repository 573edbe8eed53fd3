using System.Drawing;
using GameApplication.Overlay;

namespace GameApplication.WindowExtras;

/// <summary>What the window draws in GL over the scene's frame: the scene browser, the help screen (F1), or the status line and the scrub bar while paused, slowed or comparing.</summary>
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

    /// <summary>The lines last drawn, the drawable's height then and where the panel was, for a click and for tests.</summary>
    (IReadOnlyList<OverlayLine> Lines, int Height, bool AtBottom) shown = ([], 0, false);

    /// <summary>The lines on screen: what the last <see cref="Draw"/> drew.</summary>
    public IReadOnlyList<OverlayLine> Shown => shown.Lines;

    public void Draw(SceneNavigator navigator, HostStatus status, string? notice, int w, int h)
    {
        IReadOnlyList<OverlayLine> lines = [];
        bool atBottom = false;
        text.Scale = DefaultScale;
        if (navigator.Browsing)
            lines = navigator.Browser.Lines(text.Rows(h), text.Columns(w), Cli.GalleryCommand.ChapterTitles);
        else if (ShowingHelp)
            lines = FitHeight(text, columns => HelpScreen.Lines(navigator.Scene, navigator.Position, status, HostControls.KeyTable, columns, navigator.SourceName), w, h);
        else
        {
            lines = StatusLines(status, notice, text.Columns(w));
            atBottom = true;
        }
        text.Draw(lines, w, h, atBottom);
        shown = (lines, h, atBottom);
        if (!navigator.Browsing && !ShowingHelp && ShowsScrubBar(status))
            text.DrawRectangles(ScrubBar.Layout(navigator.Scene.GoldenFrames, status.Frame, w), w, h);
    }

    /// <summary>The frame a click at (x, y) goes to while the scrub bar is up, or null.</summary>
    public int? ScrubBarFrameAt(MainGameWindow window, int x, int y)
    {
        var status = window.Status;
        return !ShowingHelp && ShowsScrubBar(status)
            ? ScrubBar.FrameAt(x, y, window.Navigator.Scene.GoldenFrames, status.Frame, window.ClientSize.Width) : null;
    }

    /// <summary>The scrub bar is up whenever the status line is (paused, slowed, comparing, typing a frame), as the timeline's keys pause.</summary>
    public static bool ShowsScrubBar(HostStatus status) => status.Paused || status.SlowMotion || status.Mode != null || status.TypedFrame != null;

    /// <summary>The status line while paused, slowed, comparing or typing a frame number, wrapped; the comparison's verdict; the notice (F12, F10) under it.</summary>
    public static IReadOnlyList<OverlayLine> StatusLines(HostStatus status, string? notice, int columns)
    {
        var lines = new List<OverlayLine>();
        if (ShowsScrubBar(status))
            lines.AddRange(HelpScreen.Wrap(HelpScreen.StatusLine(status), columns).Select(l => new OverlayLine(l, Color.FromArgb(160, 255, 160))));
        foreach (var verdict in status.Verdict ?? [])
        {
            var colour = verdict.Passed switch { true => Color.FromArgb(90, 255, 90), false => Color.FromArgb(255, 110, 110), null => Color.FromArgb(200, 200, 200) };
            lines.AddRange(HelpScreen.Wrap(verdict.Text, columns).Select(l => new OverlayLine(l, colour)));
        }
        if (notice != null) lines.AddRange(HelpScreen.Wrap(notice, columns).Select(l => new OverlayLine(l, Color.FromArgb(255, 230, 90))));
        return lines;
    }

    const int DefaultScale = 2;

    /// <summary>How many browser previews are still being read.</summary>
    public int PreviewsPending => text.PreviewsPending;

    /// <summary>
    /// <paramref name="layout"/>'s lines for the width at the overlay's scale, or, where they are more than the window's
    /// height holds (the help at 600 px high), laid out again at half the scale: every line whole on screen, smaller.
    /// </summary>
    public static IReadOnlyList<OverlayLine> FitHeight(OverlayText text, Func<int, IReadOnlyList<OverlayLine>> layout, int w, int h)
    {
        var lines = layout(text.Columns(w));
        if (lines.Count <= text.Rows(h) || text.Scale == 1) return lines;
        text.Scale = 1;
        return layout(text.Columns(w));
    }

    /// <summary>What the line on screen at pixel (x, y) from the window's top-left chooses (a browser row: a catalogue index), or null.</summary>
    public int? ChoiceAt(int x, int y) =>
        text.LineAt(shown.Lines, shown.Height, shown.AtBottom, x, y) is int row ? shown.Lines[row].Choice : null;

    /// <summary>The top of line <paramref name="row"/> of the lines on screen, in pixels from the window's top (for tests that click it).</summary>
    public int LineTop(int row) => text.Margin + text.Margin + row * OverlayText.LineHeight * text.Scale;

    /// <summary>The exercise comparison's side-by-side and diff images.</summary>
    public void DrawImages(IReadOnlyList<(GameFramework.Imaging.RgbaImage Image, int X, int Y, float Scale)> images, int w, int h) =>
        text.DrawImages(images, w, h);

    public void Dispose() => text.Dispose();
}
