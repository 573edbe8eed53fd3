using System.Drawing;

namespace GameApplication.Overlay;

/// <summary>
/// The timeline as a bar across the top of the window: the frames played so far filled in, a tick at each of the
/// scene's golden frames (the frames its lessons are checked at, where F9 goes), and the current frame as a taller
/// marker. The bar spans whole seconds of 60 frames, up to the last golden frame or the current frame, whichever is
/// later. Pure layout, so a test can measure the drawn ticks against it; the window draws it in the overlay, after
/// its frame was taken for screenshots and comparisons.
/// </summary>
public static class ScrubBar
{
    /// <summary>Distance from the window's edges, height of the bar, and how far the current frame's marker stands out above and below it.</summary>
    public const int Inset = 8, Height = 10, MarkerOverhang = 3, TickWidth = 2;

    public static readonly Color Track = Color.FromArgb(50, 50, 50), Played = Color.FromArgb(70, 110, 150),
        GoldenTick = Color.FromArgb(255, 230, 90), Marker = Color.White;

    /// <summary>The bar's rectangle in a window <paramref name="width"/> pixels wide (y down from the top).</summary>
    public static Rectangle Bar(int width) => new(Inset, Inset + MarkerOverhang, Math.Max(2 * TickWidth, width - 2 * Inset), Height);

    /// <summary>How many frames the bar spans: whole seconds, at least one, to the last golden or the current frame.</summary>
    public static int Span(IReadOnlyCollection<int> goldens, int frame)
    {
        int last = Math.Max(frame, goldens.Count > 0 ? goldens.Max() : 0);
        return Math.Max(60, (last + 59) / 60 * 60);
    }

    /// <summary>The left pixel column of <paramref name="frame"/>'s tick: frame 0 at the bar's left edge, the span's end at its right.</summary>
    public static int X(int frame, int span, Rectangle bar) => bar.Left + (int)((long)frame * (bar.Width - TickWidth) / span);

    /// <summary>The frame under window pixel (x, y), or null off the bar (a few pixels around it count, as the marker stands out).</summary>
    public static int? FrameAt(int x, int y, IReadOnlyCollection<int> goldens, int frame, int width)
    {
        var bar = Bar(width);
        if (y < bar.Top - MarkerOverhang || y >= bar.Bottom + MarkerOverhang || x < bar.Left || x >= bar.Right) return null;
        int span = Span(goldens, frame);
        // The first frame whose tick starts at x or right of it: a click on a tick goes to its frame, where a frame is a pixel or more wide.
        return (int)Math.Clamp(((long)(x - bar.Left) * span + bar.Width - TickWidth - 1) / (bar.Width - TickWidth), 0, span);
    }

    /// <summary>The rectangles to draw, in order (later ones over earlier ones).</summary>
    public static IReadOnlyList<(Rectangle Area, Color Color)> Layout(IReadOnlyCollection<int> goldens, int frame, int width)
    {
        var bar = Bar(width);
        int span = Span(goldens, frame), now = X(frame, span, bar);
        var shapes = new List<(Rectangle, Color)>
        {
            (bar, Track),
            (new Rectangle(bar.Left, bar.Top, now - bar.Left, bar.Height), Played),
        };
        foreach (int golden in goldens) shapes.Add((new Rectangle(X(golden, span, bar), bar.Top, TickWidth, bar.Height), GoldenTick));
        shapes.Add((new Rectangle(now, bar.Top - MarkerOverhang, TickWidth, bar.Height + 2 * MarkerOverhang), Marker));
        return shapes;
    }
}
