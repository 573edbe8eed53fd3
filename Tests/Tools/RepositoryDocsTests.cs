using GameApplication.Cli;

namespace Tests.Tools;

/// <summary>The docs check run on the repository itself, as <c>dotnet run --project GameApplication -- docs</c> does.</summary>
public class RepositoryDocsTests
{
    /// <summary>The repository root: the folder above the test binary that holds OpenGL1X.sln.</summary>
    static string RepositoryRoot()
    {
        for (var dir = new DirectoryInfo(AppContext.BaseDirectory); dir != null; dir = dir.Parent)
            if (File.Exists(Path.Combine(dir.FullName, "OpenGL1X.sln"))) return dir.FullName;
        throw new InvalidOperationException($"no OpenGL1X.sln above {AppContext.BaseDirectory}");
    }

    [Test]
    public void TheDocsCheckFindsNoProblems()
    {
        var problems = DocsCommand.Check(RepositoryRoot(), GameApplication.SceneCatalog.All, out _, out _);
        Assert.That(problems, Is.Empty,
            $"the docs check found {problems.Count} problem(s):{Environment.NewLine}{string.Join(Environment.NewLine, problems)}");
    }

    [Test]
    public void EveryPictureAndPageTheDocsLinkExists()
    {
        var problems = DocsCommand.Check(RepositoryRoot(), GameApplication.SceneCatalog.All, out _, out int pictures);
        Assert.That(problems.Where(p => p.Contains("does not exist")), Is.Empty);
        Assert.That(pictures, Is.GreaterThan(0), "the chapter pages show goldens");
    }

    [Test]
    public void TheExercisesPageListsEveryExercise()
    {
        string page = File.ReadAllText(Path.Combine(RepositoryRoot(), "docs", "exercises.md"));
        Assert.That(CheckCommand.Exercises.Select(e => e.Id).Where(id => !page.Contains($"| `{id}` |")), Is.Empty,
            "exercises missing from the table in docs/exercises.md");
    }
}
