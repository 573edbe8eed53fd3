using System.Diagnostics;
using System.Reflection.Metadata;
using System.Reflection.PortableExecutable;
using GameApplication.Cli;
using GameApplication.Grading;
using Tests.Support;

namespace Tests.Tools;

/// <summary>
/// The student project Exercises/ as a student's own repository has it: its files in a folder MyExercises/ of a clean
/// temporary folder, and beside it OpenGL1X/ with only what the project references (GameFramework,
/// Math_Implementation and the build settings; nothing of the application, no reference solution), built with
/// `dotnet build` on its own, and graded: every untouched starter fails "unchanged from the starter"; the one a
/// line was added to is judged by its picture. The copy is built in Release, the repository's starters in Debug,
/// so the fingerprint is shown to hold across both.
/// </summary>
[Order(1)] // the longest fixture of the namespace: it starts first
public class StudentTemplateTests
{
    /// <summary>What of the companion the student project references, and so what is copied beside it.</summary>
    static readonly string[] CompanionParts = ["GameFramework", "Math_Implementation", "Directory.Build.props", "Directory.Packages.props", ".editorconfig"];

    /// <summary>The line a student adds to the polygon-modes starter: one call is enough not to be "unchanged".</summary>
    const string AddedLine = "        GL.PointSize(4.0f);";

    static string? built;
    static string? buildOutput;
    static string? copy;

    [OneTimeTearDown]
    public void RemoveTheCopy()
    {
        if (copy != null && Directory.Exists(copy)) Directory.Delete(copy, recursive: true);
    }

    /// <summary>Copies the template into a fresh temporary folder, changes one line of one starter and builds it in Release.</summary>
    static string BuildCopy()
    {
        if (built != null) return built;
        string root = RepositoryRoot();
        // A folder of this run's own outside the repository, as a student's machine has it; removed after the fixture.
        copy = Path.Combine(Path.GetTempPath(), $"opengl1x-student-template-{Environment.ProcessId}");
        if (Directory.Exists(copy)) Directory.Delete(copy, recursive: true);
        Copy(Path.Combine(root, "Exercises"), Path.Combine(copy, "MyExercises"));
        foreach (var part in CompanionParts) Copy(Path.Combine(root, part), Path.Combine(copy, "OpenGL1X", part));

        string starter = Path.Combine(copy, "MyExercises", "PolygonModes.cs");
        string source = File.ReadAllText(starter);
        const string anchor = "        // Your drawing here.";
        Assert.That(source, Does.Contain(anchor));
        File.WriteAllText(starter, source.Replace(anchor, AddedLine + "\n" + anchor, StringComparison.Ordinal));

        var start = new ProcessStartInfo("dotnet", ["build", "-c", "Release", "-nologo"])
        {
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            WorkingDirectory = Path.Combine(copy, "MyExercises"),
        };
        start.Environment["MSBUILDDISABLENODEREUSE"] = "1"; // no build server left running after the test
        using var process = Process.Start(start)!;
        var stdout = process.StandardOutput.ReadToEndAsync();
        var stderr = process.StandardError.ReadToEndAsync();
        if (!process.WaitForExit(300_000))
        {
            process.Kill(entireProcessTree: true);
            Assert.Fail("dotnet build of the template copy did not finish in 300 s");
        }
        buildOutput = stdout.Result + stderr.Result;
        Assert.That(process.ExitCode, Is.Zero, buildOutput);
        string dll = Path.Combine(copy, "MyExercises", "bin", "Release", "net10.0", "MyExercises.dll");
        Assert.That(File.Exists(dll), Is.True, buildOutput);
        return built = dll;
    }

    static void Copy(string from, string to)
    {
        if (File.Exists(from))
        {
            File.Copy(from, to);
            return;
        }
        Directory.CreateDirectory(to);
        foreach (var file in Directory.EnumerateFiles(from))
            File.Copy(file, Path.Combine(to, Path.GetFileName(file)));
        foreach (var folder in Directory.EnumerateDirectories(from).Where(d => Path.GetFileName(d) is not ("bin" or "obj")))
            Copy(folder, Path.Combine(to, Path.GetFileName(folder)));
    }

    static string RepositoryRoot()
    {
        for (var dir = new DirectoryInfo(AppContext.BaseDirectory); dir != null; dir = dir.Parent)
            if (File.Exists(Path.Combine(dir.FullName, "OpenGL1X.sln"))) return dir.FullName;
        throw new InvalidOperationException("no OpenGL1X.sln above the test binary");
    }

    [Test]
    public void TheCopyBuildsAgainstGameFrameworkAloneWithoutAWarning()
    {
        string dll = BuildCopy();
        Assert.Multiple(() =>
        {
            Assert.That(buildOutput, Does.Not.Match(@"warning [A-Z]+[0-9]+"), "the starters build without a warning");
            Assert.That(ReferencedAssemblies(dll), Is.SubsetOf(StudentLibraries), "the student's build references only the student's library");
            Assert.That(File.Exists(Path.Combine(Path.GetDirectoryName(dll)!, "GameApplication.dll")), Is.False, "no reference solutions in the student's build");
            Assert.That(File.Exists(Path.Combine(Path.GetDirectoryName(dll)!, "GameHosting.dll")), Is.False, "no host in the student's build");
        });
    }

    [Test]
    public void EveryUntouchedStarterOfTheCopyGradesUnchangedAndTheChangedOneIsJudged()
    {
        string dll = BuildCopy();
        string report = Path.Combine(TestContext.CurrentContext.WorkDirectory, "student-template-report");
        var result = Cli.Run("check", "--all", "--assembly", dll, "--out", report);
        // "UNCHANGED STARTER  culling  unchanged from the starter …": the outcome, the id, the detail.
        var lines = result.Stdout.Split('\n').Select(l => System.Text.RegularExpressions.Regex.Match(l, "^(?<outcome>[A-Z]+(?: [A-Z]+)?) +(?<id>[a-z0-9-]+) +(?<detail>.*)$"))
            .Where(m => m.Success && Enum.GetValues<Outcome>().Any(o => o.Label() == m.Groups["outcome"].Value)).ToList();
        var exercises = CheckCommand.Exercises.Select(e => e.Id).ToList();
        Assert.Multiple(() =>
        {
            Assert.That(result.ExitCode, Is.EqualTo(1), result.Stderr);
            Assert.That(lines, Has.Count.EqualTo(exercises.Count), result.Stdout);
            foreach (var id in exercises.Where(id => id != "polygon-modes"))
                Assert.That(lines.SingleOrDefault(m => m.Groups["id"].Value == id)?.Value,
                    Does.StartWith("UNCHANGED STARTER ").And.Contain(StarterFingerprint.UnchangedReason), $"{id} is the untouched starter");
            var changed = lines.Single(m => m.Groups["id"].Value == "polygon-modes").Value;
            Assert.That(changed, Does.StartWith("FAIL ").And.Not.Contain(StarterFingerprint.UnchangedReason).And.Contain("rubric"),
                "one added line makes the starter the student's: it is rendered and judged by its picture (polygon-modes by its rubric)");
        });
    }

    [Test]
    public void TheCommittedFingerprintsAreThoseOfTheStartersBuiltInDebugAndInRelease()
    {
        string release = BuildCopy();
        var debug = StarterFingerprint.Of(CheckCommand.StarterAssemblyPath);
        var fromRelease = StarterFingerprint.Of(release);
        Assert.Multiple(() =>
        {
            Assert.That(debug.Keys, Is.EquivalentTo(CheckCommand.Exercises.Select(e => e.Id)), "a starter for every exercise");
            Assert.That(StarterFingerprint.Format(debug), Is.EqualTo(StarterFingerprint.Format(StarterFingerprint.Starters)),
                "GameApplication/Grading/starter-fingerprints.txt is stale: write it anew as its first lines say");
            foreach (var (id, fingerprint) in debug.Where(d => d.Key != "polygon-modes"))
                Assert.That(fromRelease[id], Is.EqualTo(fingerprint), $"{id}: Release and Debug builds of the same starter");
            Assert.That(fromRelease["polygon-modes"], Is.Not.EqualTo(debug["polygon-modes"]), "the starter with a line added");
        });
    }

    [Test]
    public void TheWindowRunsTheStudentsOwnBuildBesideTheReference()
    {
        if (string.IsNullOrEmpty(Environment.GetEnvironmentVariable("DISPLAY")))
            Assert.Ignore("no X display (DISPLAY is not set): the window test runs under Xvfb, as .ci/run does");
        string dll = BuildCopy();
        string screenshot = Path.Combine(TestContext.CurrentContext.WorkDirectory, "student-template-window.png");
        if (File.Exists(screenshot)) File.Delete(screenshot);
        var result = Cli.Run("window", "polygon-modes", "--assembly", dll, "--frames", "1", "--screenshot", screenshot);
        Assert.Multiple(() =>
        {
            Assert.That(result.ExitCode, Is.Zero, result.Stderr);
            Assert.That(result.Stdout, Does.Contain("MyExercises.PolygonModesExercise"), "the student's class runs");
            Assert.That(File.Exists(screenshot), Is.True);
        });
    }

    /// <summary>What a student's assembly may reference: the student's library, OpenTK and the runtime.</summary>
    static readonly string[] StudentLibraries = ["GameFramework", "Math_Implementation", "OpenTK", "System.Runtime", "System.Collections", "System.Linq", "netstandard", "mscorlib"];

    internal static IReadOnlyList<string> ReferencedAssemblies(string path)
    {
        using var stream = File.OpenRead(path);
        using var pe = new PEReader(stream);
        var reader = pe.GetMetadataReader();
        return reader.AssemblyReferences.Select(h => reader.GetString(reader.GetAssemblyReference(h).Name)).ToList();
    }
}
