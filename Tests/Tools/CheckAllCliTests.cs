using GameApplication;
using GameApplication.Cli;
using GameFramework.Exercises;
using Tests.Support;

namespace Tests.Tools;

/// <summary><c>check --all</c> fails every in-tree starter and passes every reference.</summary>
public class CheckAllCliTests
{
    static string Folder(string name)
    {
        string folder = Path.Combine(TestContext.CurrentContext.WorkDirectory, name);
        if (Directory.Exists(folder)) Directory.Delete(folder, recursive: true);
        return folder;
    }

    static string[] ResultLines(Cli.Result result) =>
        result.Stdout.Split('\n').Select(l => l.TrimEnd('\r')).Where(l => l.StartsWith("PASS") || l.StartsWith("FAIL")).ToArray();

    [Test]
    public void EveryInTreeStarterFails()
    {
        string report = Folder("tools-cli-starters");
        var result = Cli.Run("check", "--all", "--out", report);
        var lines = ResultLines(result);
        Assert.Multiple(() =>
        {
            Assert.That(result.ExitCode, Is.EqualTo(1), result.Stderr);
            Assert.That(lines, Has.Length.EqualTo(CheckCommand.Exercises.Count), result.Stdout);
            Assert.That(lines, Has.All.StartWith("FAIL"), result.Stdout);
            Assert.That(result.Stdout, Does.Contain($"0 of {CheckCommand.Exercises.Count} passed (the in-tree starters)"));
            Assert.That(result.Stdout, Does.Not.Contain("\r"), "redirected output has no progress bar");
            Assert.That(File.Exists(Path.Combine(report, "index.html")), Is.True);
        });
    }

    [Test]
    public void EveryReferencePassesAgainstItself()
    {
        string report = Folder("tools-cli-references");
        var result = Cli.Run("check", "--all", "--reference", "--out", report);
        var lines = ResultLines(result);
        Assert.Multiple(() =>
        {
            Assert.That(result.ExitCode, Is.Zero, result.Stdout + result.Stderr);
            Assert.That(lines, Has.Length.EqualTo(CheckCommand.Exercises.Count));
            Assert.That(lines, Has.All.StartWith("PASS").And.All.Contain("100.000"), result.Stdout);
        });
        string html = File.ReadAllText(Path.Combine(report, "index.html"));
        foreach (var exercise in CheckCommand.Exercises)
        {
            Assert.That(html, Does.Contain($"id=\"{exercise.Id}\""), exercise.Id);
            Assert.That(File.Exists(Path.Combine(report, exercise.Id, $"frame-{exercise.GoldenFrames[0]}.reference.png")), Is.True, exercise.Id);
        }
    }

    [Test]
    public void AStudentAssemblyIsLoadedAndItsClassesChecked()
    {
        // The test assembly stands in for a student's: it was built against GameFramework and marks one
        // real exercise (StudentVboCube) and several test-only ids, which the checker warns about.
        string report = Folder("tools-cli-student");
        string assembly = typeof(CheckAllCliTests).Assembly.Location;
        var result = Cli.Run("check", StudentVboCube.Id, "polygon-modes", "--assembly", assembly, "--out", report);
        var lines = ResultLines(result);
        Assert.Multiple(() =>
        {
            Assert.That(result.ExitCode, Is.EqualTo(1), "polygon-modes has no implementation in it");
            Assert.That(lines, Has.Length.EqualTo(2));
            Assert.That(lines[0], Does.StartWith($"PASS  {StudentVboCube.Id}"), result.Stdout + result.Stderr);
            Assert.That(lines[1], Does.StartWith("FAIL  polygon-modes").And.Contain("no class in Tests is marked [Exercise(\"polygon-modes\")]"));
            Assert.That(result.Stderr, Does.Contain("warning").And.Contain($"[Exercise(\"{ExerciseTestScenes.Id}\")]").And.Contain("no such exercise"));
            Assert.That(result.Stdout, Does.Contain("(Tests.dll)"));
        });
        string html = File.ReadAllText(Path.Combine(report, "index.html"));
        Assert.That(html, Does.Contain(nameof(StudentVboCube)));
    }

    [Test]
    public void TheGalleryShowsEveryScene()
    {
        string gallery = Folder("tools-cli-gallery");
        var result = Cli.Run("gallery", "--out", gallery);
        Assert.That(result.ExitCode, Is.Zero, result.Stderr);
        string html = File.ReadAllText(Path.Combine(gallery, "index.html"));
        Assert.Multiple(() =>
        {
            foreach (var scene in SceneCatalog.All)
            {
                Assert.That(html, Does.Contain($"id=\"{scene.Id}\""), scene.Id);
                foreach (var frame in scene.GoldenFrames)
                    Assert.That(File.Exists(Path.Combine(gallery, scene.Id, $"frame-{frame}.png")), Is.True, $"{scene.Id} frame {frame}");
            }
            foreach (var chapter in SceneCatalog.All.Select(s => s.Chapter).Distinct())
                Assert.That(html, Does.Contain($"<h2 id=\"chapter-{chapter}\">{chapter} {GalleryCommand.ChapterTitle(chapter)}"));
        });
    }
}

/// <summary>A student's VBO cube: the book's finished VBOExample, as a student who got it right would hand in.</summary>
[Exercise(Id)]
public sealed class StudentVboCube : GameApplication.Chapters.C10_Optimization.VBOExample
{
    public const string Id = "vbo-cube";
}
