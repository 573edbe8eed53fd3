using System.CommandLine;
using System.Reflection;
using System.Text.Json;
using GameApplication.Cli;
using GameHosting;

namespace GameApplication.Grading;

/// <summary>
/// The child side of <c>check</c>: the application run again as <c>check-worker</c> (a hidden command) renders a
/// student's implementations of some exercises at the exercises' golden frames, in a process of its own. Whatever
/// the student's code does — recurse without end, hang, allocate without bound, call <c>Environment.Exit</c>,
/// crash — it does it here, and <see cref="StudentProcesses"/> in the checker turns it into that exercise's FAIL.
/// After an exercise that threw, the worker stops and the checker starts a fresh one for the rest.
/// </summary>
/// <remarks>
/// Protocol: one JSON <see cref="WorkerMessage"/> per line on standard output (the student's own console output is
/// sent to standard error, out of the way); frames as raw RGBA files in the folder given by <c>--frames</c>. The
/// worker exits as soon as its standard input closes, so it never outlives the checker.
/// </remarks>
public static class CheckWorker
{
    public const string CommandName = "check-worker";

    public static Command Build()
    {
        var ids = new Argument<string[]>("exercise-ids") { Arity = ArgumentArity.OneOrMore };
        var assembly = new Option<string?>("--assembly");
        var frames = new Option<string>("--frames") { Required = true };
        var command = new Command(CommandName, "Internal: renders a student's exercises for `check`, in a process of its own.")
            { ids, assembly, frames };
        command.Hidden = true;
        command.SetAction(r => Run(r.GetValue(ids)!, r.GetValue(assembly), r.GetValue(frames)!));
        return command;
    }

    static int Run(string[] ids, string? assemblyPath, string framesFolder)
    {
        var protocol = new StreamWriter(Console.OpenStandardOutput()) { AutoFlush = true };
        Console.SetOut(Console.Error);
        ExitWhenTheCheckerGoes();

        Assembly assembly;
        ExerciseDiscovery discovery;
        try
        {
            assembly = assemblyPath != null ? ExerciseDiscovery.LoadAssembly(assemblyPath) : CheckCommand.StarterAssembly;
            discovery = new ExerciseDiscovery(assembly);
        }
        catch (UserError e)
        {
            Send(protocol, new WorkerMessage(WorkerMessage.Fatal, Failure: e.Message));
            return ExitCodes.Usage;
        }
        Send(protocol, new WorkerMessage(WorkerMessage.Marked, Ids: [.. discovery.Ids.Order(StringComparer.Ordinal)]));

        foreach (var id in ids)
        {
            var exercise = SceneCatalog.Find(id);
            var student = discovery.Find(id);
            Send(protocol, new WorkerMessage(WorkerMessage.Start, id, student.Name));
            if (student.Create == null)
            {
                Send(protocol, new WorkerMessage(WorkerMessage.Result, id, student.Name, Failure: student.Problem));
                continue;
            }
            var frames = exercise.GoldenFrames.Distinct().Order().ToArray();
            try
            {
                var images = OffscreenHost.Render(student.Create, frames, ExerciseChecker.Width, ExerciseChecker.Height, exercise.Script);
                foreach (var (frame, image) in images)
                {
                    Directory.CreateDirectory(Path.Combine(framesFolder, id));
                    File.WriteAllBytes(FramePath(framesFolder, id, frame), image.Pixels);
                }
                Send(protocol, new WorkerMessage(WorkerMessage.Result, id, student.Name, Frames: frames));
            }
            catch (Exception e) when (e is DllNotFoundException or EntryPointNotFoundException or OffscreenUnavailableException)
            {
                // Not the student's doing: this machine cannot render offscreen at all.
                Send(protocol, new WorkerMessage(WorkerMessage.Fatal, Failure: e.Message, Environment: true));
                return ExitCodes.Failure;
            }
            catch (Exception e)
            {
                Send(protocol, new WorkerMessage(WorkerMessage.Result, id, student.Name, Failure: ExerciseChecker.Explain(e, assembly)));
                // What a failed scene leaves behind (a half-initialised manager, a thread it started) must not reach
                // the next exercise: the checker starts a fresh process for the rest.
                return ExitCodes.Success;
            }
        }
        return ExitCodes.Success;
    }

    public static string FramePath(string folder, string id, int frame) => Path.Combine(folder, id, $"frame-{frame}.rgba");

    static void Send(StreamWriter protocol, WorkerMessage message) => protocol.WriteLine(JsonSerializer.Serialize(message));

    /// <summary>The checker keeps our standard input open; when it closes, the checker is gone (killed, interrupted), and so are we.</summary>
    static void ExitWhenTheCheckerGoes()
    {
        var watcher = new Thread(() =>
        {
            using var input = Console.OpenStandardInput();
            var buffer = new byte[256];
            while (input.Read(buffer, 0, buffer.Length) > 0) { }
            Environment.Exit(ExitCodes.Interrupted);
        }) { IsBackground = true, Name = "checker watch" };
        watcher.Start();
    }
}

/// <summary>One line of the worker's protocol.</summary>
/// <param name="Event"><see cref="Marked"/> (the ids the assembly marks), <see cref="Start"/> (an exercise begins),
/// <see cref="Result"/> (its frames are written, or why not), <see cref="Fatal"/> (nothing can be checked).</param>
public sealed record WorkerMessage(string Event, string? Id = null, string? Student = null, string? Failure = null,
    int[]? Frames = null, string[]? Ids = null, bool Environment = false)
{
    public const string Marked = "marked", Start = "start", Result = "result", Fatal = "fatal";
}
