using GameApplication.Cli;

namespace Tests.Tools;

/// <summary>The docs check run on the repository itself, as <c>dotnet run --project GameApplication -- docs</c> does.</summary>
public class RepositoryDocsTests
{
    static string RepositoryRoot() => Tests.Support.Repository.Root();

    [Test]
    public void TheDocsCheckFindsNoProblems()
    {
        var problems = DocsCommand.Check(RepositoryRoot(), GameApplication.SceneCatalog.All, out _, out int pictures);
        Assert.That(problems, Is.Empty,
            $"the docs check found {problems.Count} problem(s):{Environment.NewLine}{string.Join(Environment.NewLine, problems)}");
        Assert.That(pictures, Is.GreaterThan(0), "the chapter pages show goldens, so the check of their links ran");
    }

    [Test]
    public void TheExercisesPageListsEveryExercise()
    {
        string page = File.ReadAllText(Path.Combine(RepositoryRoot(), "docs", "exercises.md"));
        Assert.That(CheckCommand.Exercises.Select(e => e.Id).Where(id => !page.Contains($"| `{id}` |")), Is.Empty,
            "exercises missing from the table in docs/exercises.md");
    }
}
