using System.Globalization;
using System.CommandLine;
using System.Text;
using GameFramework;
using GameApplication.Grading;
using GameFramework.Imaging;
using GameApplication.Reports;
using GameHosting.Imaging;
using GameHosting;

namespace GameApplication.Cli;

/// <summary>
/// <c>gallery [--out DIR] [--docs DIR]</c>: renders every scene of the catalogue at its golden frames (800x600)
/// and writes a static contact sheet, DIR/index.html, grouped by book chapter and section.
/// </summary>
public static class GalleryCommand
{
    public const string DefaultOut = "gallery";
    public const string DefaultDocs = "docs/chapters";

    /// <summary>The book's chapter titles, from its table of contents.</summary>
    public static readonly IReadOnlyDictionary<string, string> ChapterTitles = new Dictionary<string, string>
    {
        ["1.3"] = "Getting a window",
        ["1.4"] = "OpenGL States and Primitives",
        ["1.5"] = "Transformations And Matrices",
        ["1.6"] = "Colors and Lights",
        ["1.7"] = "Blending and Fog",
        ["1.8"] = "Texture Mapping",
        ["1.9"] = "Particles",
        ["1.10"] = "Optimization",
        ["1.11"] = "Advanced Topics",
    };

    public static Command Build()
    {
        var outDir = new Option<string>("--out") { Description = "Folder for index.html and the frames.", DefaultValueFactory = _ => DefaultOut };
        var docs = new Option<string>("--docs") { Description = "Folder of the chapter pages (<chapter>.md) the cards link to.", DefaultValueFactory = _ => DefaultDocs };
        var command = new Command("gallery", "Render every scene and write an HTML contact sheet grouped by book chapter and section.") { outDir, docs };
        command.SetAction(r => Run(r.GetValue(outDir)!, r.GetValue(docs)!, SceneCatalog.All, r.InvocationConfiguration.Output, r.InvocationConfiguration.Error));
        return command;
    }

    public sealed record Card(SceneInfo Scene, IReadOnlyList<int> Frames, string? Failure);

    public static int Run(string outDir, string docsDir, IReadOnlyList<SceneInfo> scenes, TextWriter stdout, TextWriter stderr)
    {
        OptionValues.CheckOutput("--out", outDir, isFolder: true);
        var cards = new List<Card>();
        using (var progress = new Progress("gallery", scenes.Count, stdout))
        {
            foreach (var scene in scenes)
            {
                progress.Working(scene.Id);
                var frames = scene.GoldenFrames.Distinct().Order().ToArray();
                // Scenes of the catalogue are ours, but one broken scene must not cost the whole sheet.
                var outcome = ExerciseChecker.RenderOnOwnThread(scene.Create, frames, scene.Script, IsolationLimits.DefaultTimeout);
                foreach (var (frame, image) in outcome.Images ?? [])
                    PngWriter.Write(Path.Combine(outDir, scene.Id, $"frame-{frame}.png"), image);
                cards.Add(new Card(scene, frames, outcome.Failure));
                progress.Step(outcome.Failure == null
                    ? $"{Path.Combine(outDir, scene.Id)}: {string.Join(", ", frames.Select(f => $"frame-{f}.png"))}"
                    : $"{scene.Id}: render failed: {outcome.Failure}");
            }
        }
        string page = Path.Combine(outDir, "index.html");
        try
        {
            AtomicFile.WriteAllText(page, Html(cards, outDir, docsDir));
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new UserError($"{page}: cannot write the gallery ({e.Message})");
        }
        stdout.WriteLine($"{cards.Count} scenes; open {page}");
        int failed = cards.Count(c => c.Failure != null);
        if (failed > 0) stderr.WriteLine($"{failed} scene(s) failed to render; their cards say why");
        return failed == 0 ? 0 : 1;
    }

    public static string Html(IReadOnlyList<Card> cards, string outDir, string docsDir)
    {
        var chapters = cards.GroupBy(c => c.Scene.Chapter).ToList();
        var html = new HtmlPage("OpenGL1X gallery", """
            nav a{margin-right:1em}
            h3{margin:.6em 0 .4em;color:#355;font-size:1em}
            .chapter{display:flex;flex-wrap:wrap;gap:0 18px;align-items:flex-start}
            .section{max-width:100%}
            .cards{display:flex;flex-wrap:wrap;gap:12px}
            .card{width:240px;background:#fff;border:1px solid #ccc;border-radius:6px;padding:8px;font-size:.85em}
            .card img.thumb{width:240px;height:180px;display:block;border:1px solid #999}
            .card code{font-weight:bold}
            .strip{display:flex;gap:3px;margin-top:4px}
            .strip figure{margin:0}
            .strip img{width:70px;height:52px}
            .exercise{background:#fd6;border-radius:3px;padding:0 4px;font-size:.85em}
            .keys{color:#444}
            """);
        html.Heading(1, "OpenGL1X: every scene of the companion")
            .Raw($"<p>{cards.Count} scenes in book order, each at its golden frames (800x600). ")
            .Raw("Open one in the window with <code>dotnet run --project GameApplication -- window &lt;id&gt;</code>.</p><nav>");
        foreach (var chapter in chapters) html.Raw($"<a href=\"#chapter-{Encode(chapter.Key)}\">{Encode(chapter.Key)} {Encode(ChapterTitle(chapter.Key))}</a>");
        html.Raw("</nav>");
        foreach (var chapter in chapters)
        {
            string docsPage = Path.Combine(docsDir, chapter.Key + ".md");
            string docsLink = File.Exists(docsPage)
                ? $" <small><a href=\"{Encode(HtmlPage.Link(outDir, docsPage))}\">chapter page</a></small>"
                : " <small>(no chapter page yet)</small>";
            html.Raw($"<h2 id=\"chapter-{Encode(chapter.Key)}\">{Encode(chapter.Key)} {Encode(ChapterTitle(chapter.Key))}{docsLink}</h2>");
            // Sections flow side by side, so a chapter of many one-scene sections stays compact.
            html.Raw("<div class=chapter>");
            foreach (var section in chapter.GroupBy(c => (c.Scene.Section, c.Scene.SectionTitle)))
            {
                html.Raw($"<div class=section><h3>{Encode(section.Key.Section)} {Encode(section.Key.SectionTitle)}</h3><div class=cards>");
                foreach (var card in section) html.Raw(CardHtml(card, outDir, docsPage));
                html.Raw("</div></div>");
            }
            html.Raw("</div>");
        }
        return html.ToString();
    }

    static string CardHtml(Card card, string outDir, string docsPage)
    {
        var s = card.Scene;
        var html = new StringBuilder($"<div class=card id=\"{Encode(s.Id)}\">");
        if (card.Failure == null)
            html.Append(CultureInfo.InvariantCulture, $"<a href=\"{Encode(s.Id)}/frame-{card.Frames[0]}.png\"><img class=thumb src=\"{Encode(s.Id)}/frame-{card.Frames[0]}.png\" alt=\"{Encode(s.Title)}\"></a>");
        else
            html.Append(CultureInfo.InvariantCulture, $"<p class=failed>render failed: {Encode(card.Failure)}</p>");
        html.Append(CultureInfo.InvariantCulture, $"<div><code>{Encode(s.Id)}</code>{(s.IsExercise ? " <span class=exercise>exercise</span>" : "")}</div>")
            .Append(CultureInfo.InvariantCulture, $"<div><b>{Encode(s.Title)}</b></div><div>{Encode(s.Teaches)}</div>");
        if (s.Keys.Length > 0) html.Append(CultureInfo.InvariantCulture, $"<div class=keys><b>Keys:</b> {Encode(s.Keys)}</div>");
        if (card.Frames.Count > 1 && card.Failure == null)
        {
            html.Append("<div class=strip>");
            foreach (var frame in card.Frames)
                html.Append(HtmlPage.Figure($"{s.Id}/frame-{frame}.png", $"frame {frame}", $"frame {frame}"));
            html.Append("</div>");
        }
        if (File.Exists(docsPage)) html.Append(CultureInfo.InvariantCulture, $"<div><a href=\"{Encode(HtmlPage.Link(outDir, docsPage))}\">docs: {Encode(Path.GetFileName(docsPage))}</a></div>");
        return html.Append("</div>").ToString();
    }

    public static string ChapterTitle(string chapter) => ChapterTitles.TryGetValue(chapter, out var title) ? title : "";

    static string Encode(string text) => HtmlPage.Encode(text);
}
