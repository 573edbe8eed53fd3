using GameApplication;
using GameApplication.Cli;
using GameApplication.Grading;
using Tests.Support;

namespace Tests.Tools;

/// <summary>
/// The check and gallery commands end to end. They run in this process (the students' code still runs in processes
/// of its own); one test runs the real executable, for what only a child process shows: Main's exit code and output
/// redirected to a file.
/// </summary>
[Order(3)] // the longest fixtures of the namespace start first, so the others fill the second thread beside them
public class CheckAllCliTests
{
    static string Folder(string name)
    {
        string folder = Path.Combine(TestContext.CurrentContext.WorkDirectory, name);
        if (Directory.Exists(folder)) Directory.Delete(folder, recursive: true);
        return folder;
    }

    static string[] ResultLines(string stdout) =>
        stdout.Split('\n').Select(l => l.TrimEnd('\r')).Where(l => Enum.GetValues<GameApplication.Grading.Outcome>().Any(o => l.StartsWith(GameApplication.Grading.Outcomes.Label(o) + " ", StringComparison.Ordinal))).ToArray();

    static (int ExitCode, string Stdout, string Stderr) Check(params string[] args)
    {
        var (stdout, stderr) = (new StringWriter(), new StringWriter());
        int code = Program.Run(["check", .. args], stdout, stderr);
        return (code, stdout.ToString(), stderr.ToString());
    }

    [Test]
    public void InTreeStartersFailAsTheRealProgramWithRedirectedOutput()
    {
        string report = Folder("tools-cli-starters");
        var result = Cli.Run("check", "rotate", "box-demo", "--out", report);
        var lines = ResultLines(result.Stdout);
        Assert.Multiple(() =>
        {
            Assert.That(result.ExitCode, Is.EqualTo(1), result.Stderr);
            Assert.That(lines, Has.Length.EqualTo(2), result.Stdout);
            Assert.That(lines, Has.All.StartWith("UNCHANGED STARTER ").And.All.Contain(StarterFingerprint.UnchangedReason), result.Stdout);
            Assert.That(result.Stdout, Does.Contain("0 of 2 passed (the in-tree starters)"));
            Assert.That(result.Stdout, Does.Not.Contain("\r"), "redirected output has no progress bar");
            Assert.That(File.Exists(Path.Combine(report, "index.html")), Is.True);
            Assert.That(File.ReadAllLines(Path.Combine(report, "summary.csv")), Has.Length.EqualTo(3));
        });
    }

    [Test]
    public void AStudentAssemblyIsCheckedItsStrayIdsWarnedAndItsMissingExercisesFailed()
    {
        string report = Folder("tools-cli-student");
        string assembly = StudentAssemblies.Build("Mixed", StudentAssemblies.MixedSource);
        var (code, stdout, stderr) = Check("polygon-modes", "vbo-cube", "--assembly", assembly, "--out", report);
        var lines = ResultLines(stdout);
        Assert.Multiple(() =>
        {
            Assert.That(code, Is.EqualTo(1), "vbo-cube has no implementation in it");
            Assert.That(lines, Has.Length.EqualTo(2));
            Assert.That(lines[0], Does.Match(@"^PASS +polygon-modes "), stdout + stderr);
            Assert.That(lines[1], Does.Match(@"^NOT SUBMITTED +vbo-cube ").And.Contain("no class in Mixed is marked [Exercise(\"vbo-cube\")]"));
            Assert.That(stderr, Does.Contain("warning").And.Contain("[Exercise(\"tools-test-no-such-exercise\")]").And.Contain("no such exercise"));
            Assert.That(stdout, Does.Contain("passed (Mixed)"), "the student is named after the assembly when --student is not given");
        });
        Assert.That(File.ReadAllText(Path.Combine(report, "index.html")), Does.Contain("Mixed.Squares"));
    }

    [Test]
    public void AReusedReportFolderKeepsNothingOfTheEarlierReport()
    {
        string report = Folder("tools-cli-reused");
        string assembly = StudentAssemblies.Build("Mixed", StudentAssemblies.MixedSource);
        Assert.That(Check("polygon-modes", "--assembly", assembly, "--out", report).ExitCode, Is.Zero);
        string earlier = Path.Combine(report, "polygon-modes", "frame-0.student.png");
        Assert.That(File.Exists(earlier), Is.True);
        File.WriteAllText(Path.Combine(report, "notes.txt"), "the instructor's own file");

        var (code, _, stderr) = Check("culling", "--out", report);
        Assert.Multiple(() =>
        {
            Assert.That(code, Is.EqualTo(1), stderr);
            Assert.That(File.Exists(earlier), Is.False, "the previous student's frames are gone");
            Assert.That(Directory.Exists(Path.Combine(report, "polygon-modes")), Is.False);
            Assert.That(File.ReadAllText(Path.Combine(report, "summary.csv")), Does.Not.Contain("polygon-modes").And.Contain("culling"));
            Assert.That(File.Exists(Path.Combine(report, "notes.txt")), Is.True, "what the report did not write is left alone");
        });
    }

    [Test]
    public void TheGalleryShowsOneSceneOfEachChapterGrouped()
    {
        // One scene per chapter: the cards and their grouping are the command's; every scene rendering is the golden tests'.
        var scenes = SceneCatalog.All.GroupBy(s => s.Chapter).Select(g => g.First()).ToList();
        string gallery = Folder("tools-cli-gallery");
        var (stdout, stderr) = (new StringWriter(), new StringWriter());
        Assert.That(GalleryCommand.Run(gallery, GalleryCommand.DefaultDocs, scenes, stdout, stderr), Is.Zero, stderr.ToString());
        string html = File.ReadAllText(Path.Combine(gallery, "index.html"));
        Assert.Multiple(() =>
        {
            foreach (var scene in scenes)
            {
                Assert.That(html, Does.Contain($"id=\"{scene.Id}\""), scene.Id);
                foreach (var frame in scene.GoldenFrames)
                    Assert.That(File.Exists(Path.Combine(gallery, scene.Id, $"frame-{frame}.png")), Is.True, $"{scene.Id} frame {frame}");
                Assert.That(html, Does.Contain($"<h2 id=\"chapter-{scene.Chapter}\">{scene.Chapter} {GalleryCommand.ChapterTitle(scene.Chapter)}"));
            }
            Assert.That(stdout.ToString(), Does.Contain($"{scenes.Count} scenes; open"));
        });
    }
}
