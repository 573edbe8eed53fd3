using System.CommandLine;
using System.Reflection;
using GameApplication.Grading;
using GameFramework;
using GradingWorker;
using GameHosting;
using GameApplication.Reports;

namespace GameApplication.Cli;

/// <summary>
/// <c>check &lt;exercise-id&gt;… | --all [--assembly PATH | --reference] [--out DIR] [--timeout S] [--memory MB]</c>:
/// renders each student implementation at the reference's golden frames in a process of its own, compares with the
/// reference, prints PASS/FAIL per exercise, writes an HTML report and a CSV, and exits 1 when any fails.
/// </summary>
public static class CheckCommand
{
    public const string DefaultOut = "check-report";

    /// <summary>
    /// One process per student (a fresh one after any exercise that crashed, hung or threw): `check --all` on the 31
    /// starters took 93 s this way against 258 s with a process per exercise (the process start, about 5 s on a
    /// loaded machine, is paid once instead of 31 times). See docs/exercises.md.
    /// </summary>
    public const Isolation DefaultIsolation = Isolation.PerStudent;

    public static Command Build()
    {
        var ids = new Argument<string[]>("exercise-ids") { Description = "Exercise ids (`list` marks them *exercise).", Arity = ArgumentArity.ZeroOrMore };
        var all = new Option<bool>("--all") { Description = "Check every exercise of the catalogue." };
        var assembly = new Option<string?>("--assembly") { Description = "The student's built .dll with [Exercise(\"<id>\")] Game classes; default: the repository's student project, Exercises/ (MyExercises.dll)." };
        var reference = new Option<bool>("--reference") { Description = "Check the reference solutions against themselves (every one must pass)." };
        var outDir = new Option<string>("--out") { Description = "Folder for the HTML report (index.html, summary.csv and the PNGs); an earlier report in it is replaced.", DefaultValueFactory = _ => DefaultOut };
        var timeout = OptionValues.Seconds("--timeout", "Time one exercise may take for all its frames before its process is killed",
            IsolationLimits.MinTimeoutSeconds, IsolationLimits.MaxTimeoutSeconds, IsolationLimits.DefaultTimeout.TotalSeconds);
        var memory = OptionValues.Int("--memory", "Megabytes of managed heap a student's process may use (the whole process: twice that)",
            IsolationLimits.MinMemoryMegabytes, IsolationLimits.MaxMemoryMegabytes, IsolationLimits.DefaultMemoryMegabytes);
        var isolation = new Option<Isolation>("--isolation") { Hidden = true, DefaultValueFactory = _ => DefaultIsolation };
        var classDir = new Option<string?>("--class") { Description = "A class: DIR holds one folder (with the student's .dll) or one .dll per student; checks everyone and writes a roster page, roster.csv and junit.xml into --out, each student's report in --out/<student>/." };
        var merge = new Option<string?>("--merge") { Description = "Build the class roster from the result.json files under DIR (one per student, e.g. the artifacts of the students' CI) without rendering; writes index.html, roster.csv and junit.xml into --out." };
        var student = new Option<string?>("--student") { Description = "The student's name, the report's title and the result's (default: the assembly's name)." };
        var gradescope = new Option<string?>("--gradescope") { Description = "Also write Gradescope's results.json to FILE (e.g. /autograder/results/results.json)." };
        var junit = new Option<string?>("--junit") { Description = "Also write the result as JUnit XML to FILE." };
        var noSandbox = new Option<bool>("--no-sandbox") { Description = "Run the students' code without the bubblewrap sandbox (with your rights; see docs/exercises.md)." };
        var command = new Command("check", "Check exercises: render the student's scene offscreen, in a process of its own, at the reference's golden frames and compare.")
            { ids, all, assembly, reference, outDir, timeout, memory, isolation, noSandbox, classDir, merge, student, gradescope, junit };
        command.SetAction(r =>
        {
            var (stdout, stderr) = (r.InvocationConfiguration.Output, r.InvocationConfiguration.Error);
            bool single = r.GetValue(student) != null || r.GetValue(gradescope) != null || r.GetValue(junit) != null;
            if (r.GetValue(merge) is { } results)
            {
                if (r.GetValue(classDir) != null || r.GetValue(assembly) != null || r.GetValue(reference) || r.GetValue(all) || (r.GetValue(ids) ?? []).Length > 0 || single)
                    throw new UserError("--merge builds the roster from result files alone; it takes only --out");
                return ClassRoster.Merge(results, r.GetValue(outDir)!, stdout);
            }
            var limits = Limits(r.GetValue(timeout), r.GetValue(memory), r.GetValue(noSandbox) || r.GetValue(reference), stderr);
            if (r.GetValue(classDir) is { } students)
            {
                if (single) throw new UserError("--student, --gradescope and --junit are for one student; --class names each by their folder and writes junit.xml itself");
                return ClassRoster.Run(students, r.GetValue(ids) ?? [], r.GetValue(all), r.GetValue(assembly), r.GetValue(reference), r.GetValue(outDir)!,
                    limits, r.GetValue(isolation), stdout, stderr);
            }
            return Run(r.GetValue(ids) ?? [], r.GetValue(all), r.GetValue(assembly), r.GetValue(reference), r.GetValue(outDir)!, limits, r.GetValue(isolation),
                stdout, stderr, r.GetValue(student), r.GetValue(gradescope), r.GetValue(junit));
        });
        return command;
    }

    /// <summary>The limits asked for; sandboxed unless told not to or the sandbox cannot run here (said in one line).</summary>
    static IsolationLimits Limits(double timeout, int memory, bool noSandbox, TextWriter stderr)
    {
        if (!noSandbox && Sandbox.Unavailable is { } why) stderr.WriteLine(Sandbox.Warning(why));
        return new(TimeSpan.FromSeconds(timeout), memory, Unsandboxed: noSandbox || Sandbox.Unavailable != null);
    }

    /// <summary>The exercises of the catalogue, in book order.</summary>
    public static IReadOnlyList<SceneInfo> Exercises => SceneCatalog.All.Where(s => s.IsExercise).ToList();

    /// <summary>
    /// The repository's student project (Exercises/, MyExercises.dll), which the application's build copies to
    /// exercises/ beside itself: what `check` and `window --student` take when no --assembly is given. It is loaded
    /// as any student's assembly is; the application never compiles against it.
    /// </summary>
    public static string StarterAssemblyPath => Path.Combine(AppContext.BaseDirectory, "exercises", "MyExercises.dll");

    /// <summary>The repository's student project, loaded (see <see cref="StarterAssemblyPath"/>).</summary>
    public static Assembly StarterAssembly => ExerciseDiscovery.LoadAssembly(StarterAssemblyPath);

    public static int Run(string[] ids, bool all, string? assemblyPath, bool reference, string outDir, IsolationLimits limits,
        Isolation isolation, TextWriter stdout, TextWriter stderr, string? studentName = null, string? gradescope = null, string? junit = null)
    {
        if (studentName is { } given && string.IsNullOrWhiteSpace(given)) throw new UserError("--student is empty: give the student's name");
        if (gradescope != null) OptionValues.CheckOutput("--gradescope", gradescope, isFolder: false);
        if (junit != null) OptionValues.CheckOutput("--junit", junit, isFolder: false);
        if (all == ids.Length > 0) throw new UserError("give exercise ids or --all (not both, not neither)");
        if (reference && assemblyPath != null) throw new UserError("--reference checks the reference solutions; it does not take --assembly");
        if (assemblyPath is { Length: 0 }) throw new UserError("--assembly is empty: give the student's built .dll");
        var exercises = all ? Exercises : ids.Distinct().Select(FindExercise).ToList();
        if (exercises.Count == 0) throw new UserError("the catalogue has no exercises yet");
        if (assemblyPath != null) ExerciseDiscovery.CheckStudentAssembly(assemblyPath);
        CheckReport.Prepare(OptionValues.CheckOutput("--out", outDir, isFolder: true));
        string who = studentName ?? (reference ? "the reference solutions" : assemblyPath != null ? Path.GetFileNameWithoutExtension(assemblyPath) : "the in-tree starters");
        // A class still as the starter left it needs no reference to fail.
        IReadOnlyDictionary<string, string> unchanged = reference ? new Dictionary<string, string>() : StarterFingerprint.Unchanged(assemblyPath ?? StarterAssemblyPath);
        var references = new References([.. exercises.Where(e => !unchanged.ContainsKey(e.Id))], limits.Timeout);
        var result = CheckOne(who, exercises, assemblyPath, reference, outDir, references, limits, isolation, stdout, stderr, out string page);
        try
        {
            if (gradescope != null) AtomicFile.WriteAllText(gradescope, AutograderFormats.Gradescope(result));
            if (junit != null) AtomicFile.WriteAllText(junit, AutograderFormats.JUnit([result]));
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new UserError($"cannot write the autograder results ({e.Message})");
        }
        stdout.WriteLine($"{result.Passed} of {result.Exercises.Count} passed ({who}); report: {page}");
        return result.Passed == result.Exercises.Count ? ExitCodes.Success : ExitCodes.Failure;
    }

    /// <summary>
    /// Checks one student's exercises (or the references) and writes their report into <paramref name="outDir"/>. Each
    /// exercise's frames are written as it is judged and only its summary is kept, so the student's images are released
    /// one exercise at a time.
    /// </summary>
    /// <param name="alone">The assembly lies among other students' (see <see cref="Sandbox.Worker"/>).</param>
    internal static StudentResult CheckOne(string who, IReadOnlyList<SceneInfo> exercises, string? assemblyPath, bool reference, string outDir,
        References references, IsolationLimits limits, Isolation isolation, TextWriter stdout, TextWriter stderr, out string page, bool alone = false)
    {
        var results = new List<ExerciseSummary>();
        var strays = new List<string>();
        int idWidth = exercises.Max(e => e.Id.Length);
        using (var progress = new Progress("check", exercises.Count, stdout))
        {
            void Done(SceneInfo exercise, string student, ExerciseChecker.RenderOutcome outcome)
            {
                var result = ExerciseChecker.Judge(exercise, student, references.Of(exercise), outcome);
                results.Add(CheckReport.WriteFrames(outDir, result));
                progress.Step(FormatLine(result.Outcome, exercise.Id, result.Describe(), idWidth));
            }
            if (reference)
            {
                foreach (var exercise in exercises)
                {
                    progress.Working(exercise.Id);
                    var frames = exercise.GoldenFrames.Distinct().Order().ToArray();
                    Done(exercise, $"reference ({exercise.Id})", ExerciseChecker.RenderOnOwnThread(exercise.Create, frames, exercise.Script, limits.Timeout));
                }
            }
            else
            {
                // A class still as the starter left it fails without being run; the others render in the student's process.
                var unchanged = StarterFingerprint.Unchanged(assemblyPath ?? StarterAssemblyPath);
                foreach (var exercise in exercises.Where(e => unchanged.ContainsKey(e.Id)))
                {
                    var starter = new ExerciseResult(exercise, unchanged[exercise.Id], Outcome.UnchangedStarter, StarterFingerprint.Reason(unchanged[exercise.Id]), []);
                    results.Add(CheckReport.WriteFrames(outDir, starter));
                    progress.Step(FormatLine(starter.Outcome, exercise.Id, starter.Describe(), idWidth));
                }
                var toRender = exercises.Where(e => !unchanged.ContainsKey(e.Id)).ToList();
                var students = new StudentProcesses(assemblyPath, limits, isolation, alone);
                if (toRender.Count > 0)
                {
                    progress.Working(toRender[0].Id);
                    students.Run(toRender, outcome =>
                    {
                        var exercise = toRender.First(e => e.Id == outcome.Id);
                        Done(exercise, outcome.StudentName.Length > 0 ? outcome.StudentName : StudentLabel(assemblyPath), outcome.Render);
                        if (results.Count < exercises.Count) progress.Working(toRender[results.Count - unchanged.Count].Id);
                    });
                }
                if (assemblyPath != null)
                {
                    IEnumerable<string> marked = toRender.Count > 0 ? students.MarkedIds : StarterFingerprint.Of(assemblyPath).Keys;
                    strays.AddRange(marked.Where(id => !Exercises.Any(e => e.Id == id)).Order(StringComparer.Ordinal));
                }
                // What the student's code printed (its first KBs), beside the report: read, never run.
                if (students.Output.Length > 0) AtomicFile.WriteAllText(Path.Combine(outDir, CheckReport.OutputFile), students.Output);
            }
        }
        foreach (var stray in strays)
            stderr.WriteLine($"warning: {assemblyPath} marks a class [Exercise(\"{stray}\")], but there is no such exercise (see `list`)");
        // In book order, as the exercises were asked for (the student's process may report them in another).
        var ordered = exercises.Select(e => results.First(r => r.Id == e.Id)).ToList();
        var result = StudentResult.Of(who, assemblyPath, null, ordered);
        page = CheckReport.Write(outDir, result);
        return result;
    }

    static string StudentLabel(string? assemblyPath) => assemblyPath != null ? Path.GetFileNameWithoutExtension(assemblyPath) : "GameApplication";

    /// <summary>"FAIL           polygon-modes  rubric 2/4, failed: …": the outcome, the id, the detail.</summary>
    public static string FormatLine(Outcome outcome, string id, string detail, int idWidth = 0) =>
        $"{outcome.Label(),-17}  {id.PadRight(idWidth)}  {detail}";

    /// <exception cref="UserError">Unknown id, or a scene that is not an exercise.</exception>
    internal static SceneInfo FindExercise(string id)
    {
        var scene = SceneCatalog.Find(id);
        if (!scene.IsExercise)
            throw new UserError($"'{id}' is a demo, not an exercise; exercises: {(Exercises.Count == 0 ? "none yet" : string.Join(", ", Exercises.Select(e => e.Id)))}");
        return scene;
    }

    /// <summary>
    /// The reference renders, made in order on a thread of their own, ahead of the students' results that need them
    /// (the references are ours: they render here, while the students' processes run; a class shares one set).
    /// </summary>
    internal sealed class References
    {
        readonly Dictionary<string, Task<ExerciseChecker.RenderOutcome>> renders = [];

        public References(IReadOnlyList<SceneInfo> exercises, TimeSpan timeout)
        {
            Task<ExerciseChecker.RenderOutcome>? previous = null;
            foreach (var exercise in exercises)
            {
                var frames = exercise.GoldenFrames.Distinct().Order().ToArray();
                var after = previous ?? Task.FromResult<ExerciseChecker.RenderOutcome>(new(null, null));
                previous = renders[exercise.Id] = after.ContinueWith(
                    _ => ExerciseChecker.RenderOnOwnThread(exercise.Create, frames, exercise.Script, timeout),
                    CancellationToken.None, TaskContinuationOptions.LongRunning, TaskScheduler.Default);
            }
        }

        public ExerciseChecker.RenderOutcome Of(SceneInfo exercise) => renders[exercise.Id].GetAwaiter().GetResult();
    }
}
