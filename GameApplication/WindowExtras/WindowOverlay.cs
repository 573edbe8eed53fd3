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

    public void Draw(SceneNavigator navigator, HostStatus status, string? notice, int w, int h)
    {
        if (navigator.Browsing)
            text.Draw(navigator.Browser.Lines(text.Rows(h), text.Columns(w), Cli.GalleryCommand.ChapterTitles), w, h);
        else if (ShowingHelp)
            text.Draw(HelpScreen.Lines(navigator.Scene, navigator.Position, status, HostControls.KeyTable, text.Columns(w)), w, h);
        else
        {
            if (StatusLines(status, notice, text.Columns(w)) is { Count: > 0 } lines) text.Draw(lines, w, h, atBottom: true);
            if (ShowsScrubBar(status)) text.DrawRectangles(ScrubBar.Layout(navigator.Scene.GoldenFrames, status.Frame, w), w, h);
        }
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

    /// <summary>The status line while paused, slowed, comparing or typing a frame number, wrapped, and the screenshot's notice under it.</summary>
    public static IReadOnlyList<OverlayLine> StatusLines(HostStatus status, string? notice, int columns)
    {
        var lines = new List<OverlayLine>();
        if (ShowsScrubBar(status))
            lines.AddRange(HelpScreen.Wrap(HelpScreen.StatusLine(status), columns).Select(l => new OverlayLine(l, Color.FromArgb(160, 255, 160))));
        if (notice != null) lines.AddRange(HelpScreen.Wrap(notice, columns).Select(l => new OverlayLine(l, Color.FromArgb(255, 230, 90))));
        return lines;
    }

    /// <summary>The exercise comparison's side-by-side and diff images.</summary>
    public void DrawImages(IReadOnlyList<(GameFramework.Imaging.RgbaImage Image, int X, int Y, float Scale)> images, int w, int h) =>
        text.DrawImages(images, w, h);

    public void Dispose() => text.Dispose();
}
