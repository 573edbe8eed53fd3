using GameApplication;
using GameApplication.Cli;
using GameApplication.Grading;
using GameFramework.Exercises;

namespace Tests.Tools;

/// <summary>The real exercises of the catalogue against their references and the in-tree starters.</summary>
public class CatalogueExerciseTests
{
    public static IEnumerable<TestCaseData> Exercises() =>
        CheckCommand.Exercises.Select(e => new TestCaseData(e.Id).SetName($"Exercise({e.Id})"));

    static readonly ExerciseDiscovery Starters = new(CheckCommand.StarterAssembly);

    [Test]
    public void EveryExerciseHasOneStarterAndEveryStarterAnExercise()
    {
        var exercises = CheckCommand.Exercises.Select(e => e.Id).ToList();
        Assert.Multiple(() =>
        {
            foreach (var id in exercises)
                Assert.That(Starters.Find(id).Problem, Is.Null, $"starter of {id} (add GameApplication/Exercises/...cs with [Exercise(\"{id}\")])");
            Assert.That(Starters.Ids.Except(exercises), Is.Empty, "starters whose exercise is not in the catalogue");
        });
    }

    [TestCaseSource(nameof(Exercises))]
    public void TheReferencePassesAndTheUntouchedStarterFails(string id)
    {
        var exercise = SceneCatalog.Find(id);
        var reference = ExerciseChecker.Check(exercise, new(id, "reference", exercise.Create, null), ExerciseChecker.DefaultTimeout);
        Assert.That(reference.Passed, Is.True, $"reference against itself: {reference.Describe()}");
        var starter = ExerciseChecker.Check(exercise, Starters.Find(id), ExerciseChecker.DefaultTimeout);
        Assert.Multiple(() =>
        {
            Assert.That(starter.Passed, Is.False, "an untouched starter must not pass: it would tell a student the work is done");
            Assert.That(starter.Failure, Is.Null, "the starter compiles, runs and draws without a GL error");
        });
    }
}
