using GameApplication.Overlay;
using GameFramework;

namespace GameApplication.WindowExtras;

/// <summary>
/// Which scene of the catalogue the window shows, stepping through it (PageDown/PageUp, Ctrl for a chapter)
/// and choosing from the scene browser (F2, type to filter); or one scene from outside the catalogue (the OBJ
/// viewer of <c>view FILE</c>) until the first step.
/// </summary>
internal sealed class SceneNavigator(SceneInfo first)
{
    int index = Math.Max(SceneCatalog.IndexOf(first), 0);
    SceneInfo? outside = SceneCatalog.IndexOf(first) < 0 ? first : null;

    public SceneBrowser Browser { get; } = new(SceneCatalog.All, scene => GoldenPreviews.FirstGolden(scene));
    public bool Browsing { get; private set; }

    public SceneInfo Scene => outside ?? SceneCatalog.All[index];

    public int Index => index;

    /// <summary>"15/163", or null for a scene from outside the catalogue.</summary>
    public string? Position => outside == null ? $"{index + 1}/{SceneCatalog.All.Count}" : null;

    /// <summary>"1.4.9 Quadrilaterals and Polygons — Sample (2/15)", as the window title.</summary>
    public string Title => $"{Scene.Section} {Scene.SectionTitle} — {Scene.Title}" +
        (Position != null ? $" ({Position})" : "") + "   [F1: help, F2: scenes]";

    /// <summary>Moves to catalogue scene <paramref name="to"/> (wrapping round); the same index restarts an outside scene.</summary>
    public void MoveTo(int to)
    {
        if (to != index) outside = null;
        int count = SceneCatalog.All.Count;
        index = (to % count + count) % count;
    }

    /// <summary>The first scene of the next (+1) or previous (-1) chapter.</summary>
    public int ChapterStart(int direction)
    {
        var all = SceneCatalog.All;
        string chapter = Scene.Chapter;
        int i = index;
        do i = (i + direction + all.Count) % all.Count; while (all[i].Chapter == chapter && i != index);
        while (i > 0 && all[i - 1].Chapter == all[i].Chapter) i--;
        return i;
    }

    public void OpenBrowser()
    {
        Browsing = true;
        Browser.Open(outside == null ? index : -1);
    }

    public void CloseBrowser() => Browsing = false;

    /// <summary>Where the running scene's code is (the student's in a comparison), or null for a class from outside the repository.</summary>
    public SourceLocation? Source { get; private set; }

    /// <summary>"path:line (its Render)" of the running scene, as the help shows it.</summary>
    public string SourceName { get; private set; } = "";

    /// <summary>The two lines the window prints on every scene switch: what it teaches, and where its listing is.</summary>
    public void Describe(Game game)
    {
        Source = SceneSource.Locate(game.GetType());
        SourceName = SceneSource.Name(Source, game.GetType());
        Console.WriteLine($"{Scene.Section} {Scene.Title}: {Scene.Teaches}" + (Scene.Keys.Length > 0 ? $" Keys: {Scene.Keys}" : ""));
        Console.WriteLine(SceneSource.Describe(Scene, game.GetType(), Source));
    }
}
