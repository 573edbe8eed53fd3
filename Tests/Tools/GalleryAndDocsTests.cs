using GameApplication;
using GameApplication.Cli;
using GameFramework;

namespace Tests.Tools;

public class GalleryAndDocsTests
{
    static string TempFolder(string name)
    {
        string folder = Path.Combine(TestContext.CurrentContext.WorkDirectory, name);
        if (Directory.Exists(folder)) Directory.Delete(folder, recursive: true);
        Directory.CreateDirectory(folder);
        return folder;
    }

    static SceneInfo Scene(string id, string section, string sectionTitle, int[] frames, string keys = "", bool exercise = false) =>
        new(id, section, sectionTitle, $"Title of {id}", () => new ExerciseTestScenes.UntouchedStarter(), frames, $"What {id} teaches.", keys, exercise);

    [Test]
    public void TheContactSheetGroupsByChapterAndSectionWithStripsForAnimations()
    {
        string root = TempFolder("tools-gallery");
        string docs = Path.Combine(root, "docs", "chapters");
        Directory.CreateDirectory(docs);
        File.WriteAllText(Path.Combine(docs, "1.4.md"), "# 1.4");
        var cards = new List<GalleryCommand.Card>
        {
            new(Scene("still", "1.4.5", "Points", [0]), [0], null),
            new(Scene("animated", "1.4.6", "Lines", [0, 30, 90], keys: "Space: pause", exercise: true), [0, 30, 90], null),
            new(Scene("broken", "1.5.1", "Coordinates", [0]), [0], "threw InvalidOperationException: oops"),
        };
        string html = GalleryCommand.Html(cards, Path.Combine(root, "gallery"), docs);

        int Position(string text)
        {
            int at = html.IndexOf(text, StringComparison.Ordinal);
            Assert.That(at, Is.GreaterThanOrEqualTo(0), $"missing: {text}");
            return at;
        }
        Assert.Multiple(() =>
        {
            Assert.That(Position("<h2 id=\"chapter-1.4\">1.4 OpenGL States and Primitives"), Is.LessThan(Position("<h3>1.4.5 Points</h3>")));
            Assert.That(Position("<h3>1.4.5 Points</h3>"), Is.LessThan(Position("<h3>1.4.6 Lines</h3>")));
            Assert.That(Position("<h3>1.4.6 Lines</h3>"), Is.LessThan(Position("<h2 id=\"chapter-1.5\">1.5 Transformations And Matrices")));
            Position("src=\"still/frame-0.png\"");
            Position("What animated teaches.");
            Position("<b>Keys:</b> Space: pause");
            Position("<span class=exercise>exercise</span>");
            foreach (var frame in new[] { 0, 30, 90 }) Position($"<img src=\"animated/frame-{frame}.png\" alt=\"frame {frame}\"");
            Position("href=\"../docs/chapters/1.4.md\"");
            Position("render failed: threw InvalidOperationException: oops");
            Position("1.5 Transformations And Matrices <small>(no chapter page yet)</small>");
        });
        Assert.That(html, Does.Not.Contain("still/frame-0.png\" alt=\"frame 0\""), "a still scene has no strip");
    }

    [Test]
    public void DocsCheckFindsMissingPicturesPagesAndScenes()
    {
        string root = TempFolder("tools-docs");
        Directory.CreateDirectory(Path.Combine(root, "docs", "chapters"));
        Directory.CreateDirectory(Path.Combine(root, "Tests", "Goldens", "shown"));
        File.WriteAllBytes(Path.Combine(root, "Tests", "Goldens", "shown", "frame-0.png"), [0]);
        File.WriteAllText(Path.Combine(root, "README.md"), "See [the docs](docs/README.md) and [errata](docs/errata.md).\n");
        File.WriteAllText(Path.Combine(root, "docs", "README.md"), "[1.4](chapters/1.4.md)\n```\n![not a link in code](nowhere.png)\n```\n");
        File.WriteAllText(Path.Combine(root, "docs", "chapters", "1.4.md"),
            "# 1.4\n\n![shown](../../Tests/Goldens/shown/frame-0.png)\n\n<img src=\"../../Tests/Goldens/gone/frame-0.png\">\n[web](https://example.org) [top](#top)\n");
        var scenes = new[] { Scene("shown", "1.4.1", "A", [0]), Scene("unpictured", "1.4.2", "B", [0]), Scene("homeless", "1.6.1", "C", [0]) };

        var problems = DocsCommand.Check(root, scenes, out int pages, out int pictures);
        Assert.Multiple(() =>
        {
            Assert.That(pages, Is.EqualTo(3));
            Assert.That(pictures, Is.EqualTo(2));
            Assert.That(problems, Is.EquivalentTo(new[]
            {
                "README.md:1: link docs/errata.md does not exist",
                $"docs{Path.DirectorySeparatorChar}chapters{Path.DirectorySeparatorChar}1.4.md:5: picture ../../Tests/Goldens/gone/frame-0.png does not exist",
                "docs/chapters/1.4.md: no picture of unpictured (link ../../Tests/Goldens/unpictured/frame-0.png)",
                "docs/chapters/1.6.md: missing (the chapter page of homeless)",
            }));
        });
    }

    [Test]
    public void DocsCheckWithoutADocsFolderIsAUserError()
    {
        string root = TempFolder("tools-docs-none");
        var e = Assert.Throws<UserError>(() => DocsCommand.Check(root, [], out _, out _));
        Assert.That(e!.Message, Does.Contain("no docs/ folder"));
    }
}
