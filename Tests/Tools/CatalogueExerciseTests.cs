using GameFramework;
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
                Assert.That(Starters.Find(id).Problem, Is.Null, $"starter of {id} (add Exercises/...cs with [Exercise(\"{id}\")])");
            Assert.That(Starters.Ids.Except(exercises), Is.Empty, "starters whose exercise is not in the catalogue");
        });
    }

    /// <summary>
    /// Every untouched starter renders without error and fails against its reference: a starter that passed would tell
    /// a student the work is done. (The starters are the companion's own code, so they render here; a student's
    /// code runs in a process of its own, IsolationChecks.)
    /// </summary>
    [TestCaseSource(nameof(Exercises))]
    public void TheUntouchedStarterFails(string id)
    {
        var exercise = SceneCatalog.Find(id);
        var frames = exercise.GoldenFrames.Distinct().Order().ToArray();
        var starter = Starters.Find(id);
        ExerciseChecker.RenderOutcome Render(Func<Game> create) => ExerciseChecker.RenderOnOwnThread(create, frames, exercise.Script, IsolationLimits.DefaultTimeout);
        var result = ExerciseChecker.Judge(exercise, starter.Name, Render(exercise.Create), Render(starter.Create!));
        Assert.Multiple(() =>
        {
            Assert.That(result.Passed, Is.False, "an untouched starter must not pass: it would tell a student the work is done");
            Assert.That(result.Failure, Is.Null, "the starter compiles, runs and draws without a GL error");
        });
    }
}
