using System.Drawing;
using System.Globalization;
using GameFramework;
using GameHosting;
using GameApplication.WindowExtras;

namespace GameApplication.Overlay;

/// <summary>What the window's host is doing, for the overlay's status line.</summary>
/// <param name="Frame">The frame on screen: how many 1/60 s steps the scene has run.</param>
/// <param name="Fps">Frames per second the window draws (real time).</param>
/// <param name="Mode">The student-vs-reference view, or null outside an exercise comparison.</param>
/// <param name="Verdict">The comparison's live verdict on the frame on screen, or null.</param>
public sealed record HostStatus(int Frame, double Fps, bool Paused, bool SlowMotion, string? Mode = null, string? TypedFrame = null,
    IReadOnlyList<VerdictLine>? Verdict = null);

/// <summary>The text of the F1 help overlay and the status line; pure, so it is tested without GL.</summary>
public static class HelpScreen
{
    static readonly Color Heading = Color.FromArgb(255, 230, 90), Key = Color.FromArgb(150, 220, 255), Status = Color.FromArgb(160, 255, 160);

    /// <summary>"frame 120  60 fps  PAUSED (. steps)  SLOW MOTION x0.25".</summary>
    public static string StatusLine(HostStatus status)
    {
        var line = string.Create(CultureInfo.InvariantCulture, $"frame {status.Frame}  {status.Fps:0} fps");
        if (status.Paused) line += "  PAUSED (. or Right steps 1/60 s)";
        if (status.SlowMotion) line += string.Create(CultureInfo.InvariantCulture, $"  SLOW MOTION x{FixedStepLoop.SlowMotionSpeed:0.##}");
        if (status.Mode != null) line += $"  {status.Mode}";
        if (status.TypedFrame != null) line += $"  go to frame: {status.TypedFrame}_ (Enter)";
        return line;
    }

    /// <summary>The full help: section, scene, what it teaches, its keys, the host's keys, the status.</summary>
    /// <param name="position">"22/180" in the catalogue, or null for a scene from outside it.</param>
    /// <param name="columns">Characters per line; longer text is wrapped at spaces.</param>
    /// <param name="source">"path:line (its Render)" of the scene's code, or null when not known.</param>
    public static IReadOnlyList<OverlayLine> Lines(SceneInfo scene, string? position, HostStatus status, IEnumerable<(string Keys, string Does)> hostKeys, int columns,
        string? source = null)
    {
        var lines = new List<OverlayLine>();
        void Add(string text, Color color) { foreach (var l in Wrap(text, columns)) lines.Add(new(l, color)); }
        Add($"{scene.Section} {scene.SectionTitle}", Heading);
        Add(scene.Title + (scene.IsExercise ? " (exercise)" : "") + $"   [{scene.Id}{(position != null ? $", {position}" : "")}]", Color.White);
        if (source != null) Add($"Source: {source}, {SourceEditor.Key} opens it", Key);
        lines.Add(OverlayLine.Plain(""));
        Add(scene.Teaches, Color.White);
        lines.Add(OverlayLine.Plain(""));
        Add("Scene keys: " + (scene.Keys.Length > 0 ? scene.Keys : "none"), Key);
        Add("Window keys:", Key);
        foreach (var (keys, does) in hostKeys) foreach (var l in KeyRow(keys, does, columns)) lines.Add(new(l, Key));
        lines.Add(OverlayLine.Plain(""));
        Add(StatusLine(status), Status);
        return lines;
    }

    /// <summary>A row of the key table: the keys in their column, what they do wrapped under itself (a hanging indent); narrow, the keys on a line of their own.</summary>
    public static IEnumerable<string> KeyRow(string keys, string does, int columns)
    {
        string prefix = $"  {keys,-22} ";
        if (columns - prefix.Length < 16) prefix = "    ";
        var rows = new List<string>();
        if (prefix.Length == 4) rows.Add(Abbreviate("  " + keys, columns));
        var wrapped = Wrap(does, Math.Max(1, columns - prefix.Length)).ToList();
        for (int i = 0; i < wrapped.Count; i++)
            rows.Add((i == 0 ? prefix : new string(' ', prefix.Length)) + wrapped[i]);
        return rows;
    }

    /// <summary>
    /// <paramref name="text"/> if it fits in <paramref name="columns"/>, else its words that fit followed by "...";
    /// only a first word longer than the line is cut.
    /// </summary>
    public static string Abbreviate(string text, int columns)
    {
        if (text.Length <= columns) return text;
        int room = Math.Max(0, columns - 3);
        int end = text.LastIndexOf(' ', Math.Min(room, text.Length - 1));
        while (end > 0 && text[end - 1] == ' ') end--;
        return (end > 0 ? text[..end] : text[..room]) + "...";
    }

    /// <summary>
    /// Splits at spaces so no line is longer than <paramref name="columns"/>. A word longer than a line is broken
    /// visibly: after a '/' (a path goes on at its next folder) or another separator (-, _, ., :) where there is
    /// one, else with a '-' at the end of the piece, so that nothing is lost or cut without a mark.
    /// </summary>
    public static IEnumerable<string> Wrap(string text, int columns)
    {
        var line = "";
        foreach (var word in text.Split(' '))
        {
            var w = word;
            if (w.Length == 0 && line.Length == 0) continue; // the spaces of an indent or between two words
            while (w.Length > columns)
            {
                if (line.Length > 0) { yield return line; line = ""; }
                int piece = BreakLongWord(w, columns);
                yield return w[..piece] + (piece < columns && !IsBreak(w[piece - 1]) ? "-" : "");
                w = w[piece..];
            }
            if (line.Length == 0) line = w;
            else if (line.Length + 1 + w.Length <= columns) line += " " + w;
            else { yield return line; line = w; }
        }
        yield return line;
    }

    static bool IsBreak(char c) => c is '/' or '\\' or '-' or '_' or '.' or ':';

    /// <summary>How many characters of <paramref name="word"/> (longer than <paramref name="columns"/>) go on this line:
    /// up to and with its last '/' that fits (a path breaks between folders), or its last other separator in the
    /// line's second half; else all but one column, left for the hyphen.</summary>
    static int BreakLongWord(string word, int columns)
    {
        if (columns < 2) return 1;
        int slash = word.LastIndexOfAny(['/', '\\'], columns - 1);
        if (slash > 0) return slash + 1;
        for (int i = columns - 1; i >= columns / 2; i--)
            if (IsBreak(word[i])) return i + 1;
        return columns - 1;
    }
}
