using System.IO.Pipes;
using System.Reflection;
using System.Text.Json;
using GameFramework;
using GameHosting;

namespace GradingWorker;

/// <summary>
/// The process a student's code runs in when <c>check</c> grades it (started by the grader's StudentProcesses,
/// sandboxed where bubblewrap is installed): it renders the student's implementations of some exercises at the
/// frames the grader asks for and sends them back. Whatever the student's code does — recurse without end, hang,
/// allocate without bound, call <c>Environment.Exit</c>, crash, print — it does it here, and the grader turns it into
/// that exercise's FAIL. After an exercise that threw, the worker stops and the grader starts a fresh one for the rest.
/// </summary>
/// <remarks>
/// <c>GradingWorker --channel HANDLE --assembly STUDENT.dll</c>. The job (the
/// exercises, their frames and input) arrives as one JSON line on standard input; the answers go on the inherited
/// pipe HANDLE, never on standard output, which is the student's (<see cref="ChannelReader"/> has the format). The
/// worker references GameFramework only: the reference scenes are not in this process, and an assembly that holds them
/// is refused however it is loaded. The worker exits as soon as its standard input closes: it never outlives the grader.
/// </remarks>
public static class Worker
{
    static string? current;

    public static int Main(string[] args)
    {
        GameHosting.Native.HeapThresholds.KeepHeap(); // it renders: docs/benchmarks.md, "A stable full frame"
        string? channelHandle = null, assemblyPath = null;
        for (int i = 0; i + 1 < args.Length; i += 2)
            switch (args[i])
            {
                case "--channel": channelHandle = args[i + 1]; break;
                case "--assembly": assemblyPath = args[i + 1]; break;
            }
        if (channelHandle == null || assemblyPath == null)
        {
            Console.Error.WriteLine("usage: GradingWorker --channel HANDLE --assembly STUDENT.dll; started by `check`");
            return 2;
        }
        using var pipe = new AnonymousPipeClientStream(PipeDirection.Out, channelHandle);
        var channel = new ChannelWriter(pipe);
        var job = JsonSerializer.Deserialize<WorkerJob>(Console.In.ReadLine() ?? "null") ?? throw new InvalidDataException("no job on standard input");
        ExitWhenTheGraderGoes();

        // Before any of the student's code is loaded: can this machine render at all? (After this, only the student's
        // code could claim it cannot, and the grader does not believe it.)
        try { using (new OffscreenContext(1, 1)) { } }
        catch (Exception e) when (e is DllNotFoundException or EntryPointNotFoundException or OffscreenUnavailableException)
        {
            channel.Send(new(Events.Environment, Failure: e.Message));
            return 1;
        }
        channel.Send(new(Events.Ready));

        RefuseTheReference(channel);
        Assembly assembly;
        ExerciseDiscovery discovery;
        try
        {
            assembly = ExerciseDiscovery.LoadAssembly(assemblyPath);
            discovery = new ExerciseDiscovery(assembly);
        }
        catch (SubmissionError e)
        {
            channel.Send(new(Events.Refused, Failure: e.Message));
            return 2;
        }
        channel.Send(new(Events.Marked, Ids: [.. discovery.Ids.Order(StringComparer.Ordinal)]));

        foreach (var exercise in job.Exercises)
        {
            var student = discovery.Find(exercise.Id);
            current = exercise.Id;
            channel.Send(new(Events.Start, exercise.Id, student.Name));
            if (student.Create == null)
            {
                channel.Send(new(Events.Result, exercise.Id, student.Name, Failure: student.Problem, Kind: student.ProblemKind));
                continue;
            }
            try
            {
                var images = OffscreenHost.Render(student.Create, exercise.Frames, job.Width, job.Height, exercise.Script());
                foreach (var (frame, image) in images) channel.Send(new(Events.Frame, exercise.Id, Frame: frame), image.Pixels);
                channel.Send(new(Events.Result, exercise.Id, student.Name));
            }
            catch (Exception e)
            {
                channel.Send(new(Events.Result, exercise.Id, student.Name, Failure: Failures.Explain(e, assembly), Kind: Failures.IsGLError(e) ? FailureKinds.Fail : null));
                // What a failed scene leaves behind (a half-initialised manager, a thread it started) must not reach
                // the next exercise: the grader starts a fresh process for the rest.
                return 0;
            }
        }
        return 0;
    }

    /// <summary>
    /// An assembly with the reference scenes that gets loaded anyway (the sandbox has none; without the sandbox a
    /// student may find one on disk): the exercise the student is on fails, and the process ends before the student's
    /// code can call into it.
    /// </summary>
    static void RefuseTheReference(ChannelWriter channel) =>
        AppDomain.CurrentDomain.AssemblyLoad += (_, loaded) =>
        {
            string? name = loaded.LoadedAssembly.GetName().Name;
            if (!ExerciseDiscovery.ReferenceAssemblies.Contains(name, StringComparer.OrdinalIgnoreCase)) return;
            string why = $"loaded {name}, the assembly of the reference scenes: a student's code may not use them";
            channel.Send(current != null ? new(Events.Result, current, Failure: why) : new(Events.Refused, Failure: why));
            Environment.FailFast(why);
        };

    /// <summary>The grader keeps our standard input open; when it closes, the grader is gone (killed, interrupted), and so are we.</summary>
    static void ExitWhenTheGraderGoes()
    {
        var watcher = new Thread(() =>
        {
            using var input = Console.OpenStandardInput();
            var buffer = new byte[256];
            while (input.Read(buffer, 0, buffer.Length) > 0) { }
            Environment.Exit(130);
        }) { IsBackground = true, Name = "grader watch" };
        watcher.Start();
    }
}
