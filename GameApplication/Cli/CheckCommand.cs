using System.CommandLine;
using System.Reflection;
using GameFramework;
using GameApplication.Grading;

namespace GameApplication.Cli;

/// <summary>
/// <c>check &lt;exercise-id&gt;… | --all [--assembly PATH | --reference] [--out DIR] [--timeout S]</c>: renders each
/// student implementation at the reference's golden frames, compares with the reference, prints PASS/FAIL
/// per exercise, writes an HTML report, and exits 1 when any fails.
/// </summary>
public static class CheckCommand
{
    public const string DefaultOut = "check-report";

    public static Command Build()
    {
        var ids = new Argument<string[]>("exercise-ids") { Description = "Exercise ids (`list` marks them *exercise).", Arity = ArgumentArity.ZeroOrMore };
        var all = new Option<bool>("--all") { Description = "Check every exercise of the catalogue." };
        var assembly = new Option<string?>("--assembly") { Description = "The student's built .dll with [Exercise(\"<id>\")] Game classes; default: the in-tree starters of GameApplication/Exercises." };
        var reference = new Option<bool>("--reference") { Description = "Check the reference solutions against themselves (every one must pass)." };
        var outDir = new Option<string>("--out") { Description = "Folder for the HTML report (index.html and the PNGs).", DefaultValueFactory = _ => DefaultOut };
        var timeout = new Option<double>("--timeout") { Description = "Seconds a scene may take for all its frames before it counts as hanging.", DefaultValueFactory = _ => ExerciseChecker.DefaultTimeout.TotalSeconds };
        var command = new Command("check", "Check exercises: render the student's scene offscreen at the reference's golden frames and compare.")
            { ids, all, assembly, reference, outDir, timeout };
        command.SetAction(r => Run(r.GetValue(ids) ?? [], r.GetValue(all), r.GetValue(assembly), r.GetValue(reference), r.GetValue(outDir)!, r.GetValue(timeout)));
        return command;
    }

    /// <summary>The exercises of the catalogue, in book order.</summary>
    public static IReadOnlyList<SceneInfo> Exercises => SceneCatalog.All.Where(s => s.IsExercise).ToList();

    /// <summary>The in-tree starters: GameApplication's own [Exercise] classes.</summary>
    public static Assembly StarterAssembly => typeof(CheckCommand).Assembly;

    public static int Run(string[] ids, bool all, string? assemblyPath, bool reference, string outDir, double timeoutSeconds)
    {
        if (all == ids.Length > 0) throw new UserError("give exercise ids or --all (not both, not neither)");
        if (reference && assemblyPath != null) throw new UserError("--reference checks the reference solutions; it does not take --assembly");
        if (!(timeoutSeconds > 0)) throw new UserError($"--timeout {timeoutSeconds} must be a positive number of seconds");
        var assembly = assemblyPath != null ? ExerciseDiscovery.LoadAssembly(assemblyPath) : StarterAssembly;
        var exercises = all ? Exercises : ids.Distinct().Select(FindExercise).ToList();
        if (exercises.Count == 0) throw new UserError("the catalogue has no exercises yet");

        var discovery = new ExerciseDiscovery(assembly);
        if (assemblyPath != null)
            foreach (var stray in discovery.Ids.Where(id => !Exercises.Any(e => e.Id == id)).Order())
                Console.Error.WriteLine($"warning: {assemblyPath} marks a class [Exercise(\"{stray}\")], but there is no such exercise (see `list`)");

        string who = reference ? "the reference solutions" : assemblyPath != null ? Path.GetFileName(assemblyPath) : "the in-tree starters";
        var timeout = TimeSpan.FromSeconds(timeoutSeconds);
        var results = new List<ExerciseResult>();
        int idWidth = exercises.Max(e => e.Id.Length);
        using (var progress = new Progress("check", exercises.Count))
        {
            foreach (var exercise in exercises)
            {
                progress.Working(exercise.Id);
                var student = reference
                    ? new ExerciseImplementation(exercise.Id, $"reference ({exercise.Id})", exercise.Create, null)
                    : discovery.Find(exercise.Id);
                var result = ExerciseChecker.Check(exercise, student, timeout);
                results.Add(result);
                progress.Step(FormatLine(result, idWidth));
            }
        }
        string page = CheckReport.Write(outDir, $"Exercise check: {who}", results);
        int passed = results.Count(r => r.Passed);
        Console.WriteLine($"{passed} of {results.Count} passed ({who}); report: {page}");
        return passed == results.Count ? 0 : 1;
    }

    public static string FormatLine(ExerciseResult r, int idWidth = 0) => $"{(r.Passed ? "PASS" : "FAIL")}  {r.Exercise.Id.PadRight(idWidth)}  {r.Describe()}";

    /// <exception cref="UserError">Unknown id, or a scene that is not an exercise.</exception>
    static SceneInfo FindExercise(string id)
    {
        var scene = SceneCatalog.Find(id);
        if (!scene.IsExercise)
            throw new UserError($"'{id}' is a demo, not an exercise; exercises: {(Exercises.Count == 0 ? "none yet" : string.Join(", ", Exercises.Select(e => e.Id)))}");
        return scene;
    }
}
