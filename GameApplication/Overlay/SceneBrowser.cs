using System.Drawing;
using GameFramework;

namespace GameApplication.Overlay;

/// <summary>
/// The scene browser (F2 or Tab): the catalogue by chapter and section, filtered by what is typed (matching
/// the id, the section number or the title, case-insensitively); Up/Down, PageUp/PageDown and the mouse wheel move,
/// Enter or a click opens. Each scene's row carries its preview (its first golden frame, drawn small in the row's
/// blank columns) and its index for a click. Pure state and text, so it is tested without a window.
/// </summary>
/// <param name="preview">The picture of a scene's row, or null for none (the default: no previews).</param>
public sealed class SceneBrowser(IReadOnlyList<SceneInfo> scenes, Func<SceneInfo, string?>? preview = null)
{
    /// <summary>The hint under the header: every key the browser takes, and the timeline's keys of the scene it opens.</summary>
    public const string Hint = "type to filter (id, title, section)  Up/Down PageUp/PageDown wheel: move  Enter/click: open  " +
        "F8/F9: open at frame N/next golden (, steps back)  Esc/F2: close";

    static readonly Color Chapter = Color.FromArgb(255, 230, 90), Selected = Color.FromArgb(120, 255, 120), Dim = Color.FromArgb(190, 190, 190);

    public string Filter { get; private set; } = "";

    /// <summary>Catalogue indices of the scenes that match <see cref="Filter"/>, in catalogue order.</summary>
    public IReadOnlyList<int> Matches { get; private set; } = Enumerable.Range(0, scenes.Count).ToList();

    /// <summary>Position of the highlighted scene in <see cref="Matches"/>; -1 when nothing matches.</summary>
    public int Cursor { get; private set; }

    /// <summary>The catalogue index Enter would open, or null when nothing matches.</summary>
    public int? Highlighted => Cursor >= 0 && Cursor < Matches.Count ? Matches[Cursor] : null;

    /// <summary>Starts with an empty filter and the current scene highlighted.</summary>
    public void Open(int currentScene)
    {
        SetFilter("");
        Cursor = Math.Max(0, Matches.ToList().IndexOf(currentScene));
    }

    public void Type(char c)
    {
        if (!char.IsControl(c)) SetFilter(Filter + c);
    }

    public void Backspace()
    {
        if (Filter.Length > 0) SetFilter(Filter[..^1]);
    }

    public void Move(int delta)
    {
        if (Matches.Count == 0) return;
        Cursor = Math.Clamp(Cursor + delta, 0, Matches.Count - 1);
    }

    public static bool IsMatch(SceneInfo scene, string filter) =>
        filter.Length == 0 ||
        scene.Id.Contains(filter, StringComparison.OrdinalIgnoreCase) ||
        scene.Title.Contains(filter, StringComparison.OrdinalIgnoreCase) ||
        scene.Section.StartsWith(filter, StringComparison.Ordinal);

    void SetFilter(string filter)
    {
        int? keep = Highlighted;
        Filter = filter;
        Matches = Enumerable.Range(0, scenes.Count).Where(i => IsMatch(scenes[i], filter)).ToList();
        int at = keep is int k ? Matches.ToList().IndexOf(k) : -1;
        Cursor = Matches.Count == 0 ? -1 : Math.Max(at, 0);
    }

    /// <summary>
    /// At most <paramref name="rows"/> lines: a header with the filter, then chapter and section headings with
    /// their scenes, scrolled so the highlighted scene is visible.
    /// </summary>
    public IReadOnlyList<OverlayLine> Lines(int rows, int columns, IReadOnlyDictionary<string, string> chapterTitles)
    {
        var header = new List<OverlayLine>();
        foreach (var l in HelpScreen.Wrap($"Scenes {Matches.Count}/{scenes.Count}  filter: {Filter}_", columns)) header.Add(new(l, Color.White));
        foreach (var l in HelpScreen.Wrap(Hint, columns)) header.Add(new(l, Dim));
        var body = new List<OverlayLine>();
        int highlightedLine = 0;
        string? chapter = null, section = null;
        foreach (int index in Matches)
        {
            var s = scenes[index];
            if (s.Chapter != chapter)
            {
                chapter = s.Chapter;
                section = null;
                body.Add(new(Fit($"{chapter} {chapterTitles.GetValueOrDefault(chapter, "")}", columns), Chapter));
            }
            if (s.Section != section)
            {
                section = s.Section;
                body.Add(new(Fit($"  {s.Section} {s.SectionTitle}", columns), Dim));
            }
            bool isHighlighted = index == Highlighted;
            if (isHighlighted) highlightedLine = body.Count;
            // Columns 1 to 5 are blank: the preview is drawn over them.
            body.Add(new(Fit($"{(isHighlighted ? ">" : " ")}     {s.Id}  {s.Title}{(s.IsExercise ? " *" : "")}", columns),
                isHighlighted ? Selected : Color.White) { Preview = preview?.Invoke(s), Choice = index });
        }
        if (body.Count == 0) body.Add(new("  no scene matches", Dim));
        int room = Math.Max(1, rows - header.Count);
        int first = Math.Clamp(highlightedLine - room / 2, 0, Math.Max(0, body.Count - room));
        return header.Concat(body.Skip(first).Take(room)).ToList();
    }

    static string Fit(string text, int columns) => HelpScreen.Abbreviate(text, columns);
}
