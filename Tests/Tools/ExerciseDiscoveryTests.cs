using GameApplication;
using GameFramework;
using GameApplication.Grading;
using GameFramework.Exercises;

namespace Tests.Tools;

public class ExerciseDiscoveryTests
{
    static ExerciseDiscovery Tests => new(typeof(ExerciseDiscoveryTests).Assembly);

    [Test]
    public void FindsTheMarkedGameAndMakesIt()
    {
        var found = Tests.Find(ExerciseTestScenes.Id);
        Assert.That(found.Problem, Is.Null);
        Assert.That(found.Create!(), Is.InstanceOf<ExerciseTestScenes.StudentAnswer>());
    }

    [TestCase("tools-test-twice", "several classes")]
    [TestCase("tools-test-not-a-game", "is not a GameFramework.Game subclass")]
    [TestCase("tools-test-no-constructor", "no public parameterless constructor")]
    [TestCase("tools-test-abstract", "abstract")]
    [TestCase("tools-test-missing", "no class in Tests is marked")]
    public void SaysWhyAClassCannotBeChecked(string id, string reason)
    {
        var found = Tests.Find(id);
        Assert.That(found.Create, Is.Null);
        Assert.That(found.Problem, Does.Contain(reason).And.Contain(id == "tools-test-missing" ? id : "DiscoveryCases"));
    }

    [Test]
    public void LoadingAnAlreadyLoadedAssemblyGivesTheSameTypes()
    {
        // The default load context binds a student's GameFramework reference to the running one.
        var loaded = ExerciseDiscovery.LoadAssembly(typeof(ExerciseDiscoveryTests).Assembly.Location);
        Assert.That(loaded, Is.SameAs(typeof(ExerciseDiscoveryTests).Assembly));
        var create = new ExerciseDiscovery(loaded).Find(ExerciseTestScenes.Id).Create!;
        Assert.That(create(), Is.InstanceOf<Game>());
    }

    [Test]
    public void AMissingFileIsAUserErrorNamingIt()
    {
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, "no-such-student.dll");
        var e = Assert.Throws<SubmissionError>(() => ExerciseDiscovery.LoadAssembly(path));
        Assert.That(e!.Message, Does.StartWith(path).And.Contain("no such file"));
    }

    [Test]
    public void AFileThatIsNotAnAssemblyIsAUserErrorNamingIt()
    {
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, "not-an-assembly.dll");
        File.WriteAllText(path, "this is not a PE file");
        var e = Assert.Throws<SubmissionError>(() => ExerciseDiscovery.LoadAssembly(path));
        Assert.That(e!.Message, Does.StartWith(path).And.Contain("not a .NET assembly"));
    }
}
