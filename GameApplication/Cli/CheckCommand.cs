using System.CommandLine;
using System.Reflection;
using GameApplication.Grading;
using GameFramework;
using GradingWorker;
using GameHosting;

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
        var noSandbox = new Option<bool>("--no-sandbox") { Description = "Run the students' code without the bubblewrap sandbox (with your rights; see docs/exercises.md)." };
        var classDir = new Option<string?>("--class") { Description = "A class: DIR holds one folder (with the student's .dll) or one .dll per student; checks everyone and writes a roster page and roster.csv into --out, each student's report in --out/<student>/." };
        var command = new Command("check", "Check exercises: render the student's scene offscreen, in a process of its own, at the reference's golden frames and compare.")
            { ids, all, assembly, reference, outDir, timeout, memory, isolation, noSandbox, classDir };
        command.SetAction(r =>
        {
            var limits = Limits(r.GetValue(timeout), r.GetValue(memory), r.GetValue(noSandbox) || r.GetValue(reference), r.InvocationConfiguration.Error);
            return r.GetValue(classDir) is { } students
                ? ClassRoster.Run(students, r.GetValue(ids) ?? [], r.GetValue(all), r.GetValue(assembly), r.GetValue(reference), r.GetValue(outDir)!,
                    limits, r.GetValue(isolation), r.InvocationConfiguration.Output, r.InvocationConfiguration.Error)
                : Run(r.GetValue(ids) ?? [], r.GetValue(all), r.GetValue(assembly), r.GetValue(reference), r.GetValue(outDir)!,
                    limits, r.GetValue(isolation), r.InvocationConfiguration.Output, r.InvocationConfiguration.Error);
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
        Isolation isolation, TextWriter stdout, TextWriter stderr)
    {
        if (all == ids.Length > 0) throw new UserError("give exercise ids or --all (not both, not neither)");
        if (reference && assemblyPath != null) throw new UserError("--reference checks the reference solutions; it does not take --assembly");
        if (assemblyPath is { Length: 0 }) throw new UserError("--assembly is empty: give the student's built .dll");
        var exercises = all ? Exercises : ids.Distinct().Select(FindExercise).ToList();
        if (exercises.Count == 0) throw new UserError("the catalogue has no exercises yet");
        if (assemblyPath != null) ExerciseDiscovery.CheckStudentAssembly(assemblyPath);
        CheckReport.Prepare(OptionValues.CheckOutput("--out", outDir, isFolder: true));
        // A class still as the starter left it needs no reference to fail.
        IReadOnlyDictionary<string, string> unchanged = reference ? new Dictionary<string, string>() : StarterFingerprint.Unchanged(assemblyPath ?? StarterAssemblyPath);
        var references = new References([.. exercises.Where(e => !unchanged.ContainsKey(e.Id))], limits.Timeout);
        var results = CheckOne(exercises, assemblyPath, reference, outDir, references, limits, isolation, stdout, stderr, out string page);
        int passed = results.Count(r => r.Passed);
        string who = reference ? "the reference solutions" : assemblyPath != null ? Path.GetFileName(assemblyPath) : "the in-tree starters";
        stdout.WriteLine($"{passed} of {results.Count} passed ({who}); report: {page}");
        return passed == results.Count ? ExitCodes.Success : ExitCodes.Failure;
    }

    /// <summary>Checks one student's exercises (or the references) and writes their report into <paramref name="outDir"/>.</summary>
    /// <param name="alone">The assembly lies among other students' (see <see cref="Sandbox.Worker"/>).</param>
    internal static List<ExerciseResult> CheckOne(IReadOnlyList<SceneInfo> exercises, string? assemblyPath, bool reference, string outDir,
        References references, IsolationLimits limits, Isolation isolation, TextWriter stdout, TextWriter stderr, out string page, bool alone = false)
    {
        string who = reference ? "the reference solutions" : assemblyPath != null ? Path.GetFileName(assemblyPath) : "the in-tree starters";
        var results = new List<ExerciseResult>();
        var strays = new List<string>();
        int idWidth = exercises.Max(e => e.Id.Length);
        using (var progress = new Progress("check", exercises.Count, stdout))
        {
            void Done(SceneInfo exercise, string student, ExerciseChecker.RenderOutcome outcome)
            {
                var result = ExerciseChecker.Judge(exercise, student, references.Of(exercise), outcome);
                results.Add(result);
                progress.Step(FormatLine(result, idWidth));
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
                    results.Add(new(exercise, unchanged[exercise.Id], false, StarterFingerprint.Reason(unchanged[exercise.Id]), []));
                    progress.Step(FormatLine(results[^1], idWidth));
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
                var order = exercises.Select((e, i) => (e.Id, i)).ToDictionary(x => x.Id, x => x.i, StringComparer.Ordinal);
                results.Sort((a, b) => order[a.Exercise.Id].CompareTo(order[b.Exercise.Id]));
            }
        }
        foreach (var stray in strays)
            stderr.WriteLine($"warning: {assemblyPath} marks a class [Exercise(\"{stray}\")], but there is no such exercise (see `list`)");
        page = CheckReport.Write(outDir, $"Exercise check: {who}", results);
        return results;
    }

    static string StudentLabel(string? assemblyPath) => assemblyPath != null ? Path.GetFileNameWithoutExtension(assemblyPath) : "GameApplication";

    public static string FormatLine(ExerciseResult r, int idWidth = 0) => $"{(r.Passed ? "PASS" : "FAIL")}  {r.Exercise.Id.PadRight(idWidth)}  {r.Describe()}";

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
