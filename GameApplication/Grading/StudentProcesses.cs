using System.Collections.Concurrent;
using System.Diagnostics;
using System.Globalization;
using System.Text;
using System.Text.Json;
using System.Text.RegularExpressions;
using GameApplication.Cli;
using GameFramework;
using GameFramework.Imaging;
using GradingWorker;
using System.IO.Pipes;
using System.Runtime.InteropServices;

namespace GameApplication.Grading;

/// <summary>How a student's code is fenced in: the wall-clock time an exercise may take and the memory its process may use.</summary>
/// <param name="Timeout">Per exercise, from its start to its last frame; the process is killed after it.</param>
/// <param name="MemoryMegabytes">The managed heap's hard limit (an allocation beyond it throws OutOfMemoryException);
/// the whole process (with the GL driver's memory) is killed above twice this.</param>
/// <param name="Unsandboxed">The worker runs as a plain child process, with the rights of the one checking (see <see cref="Sandbox"/>).</param>
public sealed record IsolationLimits(TimeSpan Timeout, int MemoryMegabytes, bool Unsandboxed = false)
{
    public static readonly TimeSpan DefaultTimeout = TimeSpan.FromSeconds(60);
    public const double MinTimeoutSeconds = 0.1, MaxTimeoutSeconds = 3600;
    public const int DefaultMemoryMegabytes = 1024, MinMemoryMegabytes = 256, MaxMemoryMegabytes = 65536;

    public static readonly IsolationLimits Default = new(DefaultTimeout, DefaultMemoryMegabytes);

    /// <summary>Time for the process to start (runtime, the application, the student's assembly) before the first exercise's clock runs.</summary>
    public static readonly TimeSpan StartupAllowance = TimeSpan.FromSeconds(30);

    public long ProcessLimitBytes => 2L * MemoryMegabytes * 1024 * 1024;
}

/// <summary>Whether every exercise gets a process of its own, or each student one process for all (a new one after a crash).</summary>
public enum Isolation { PerExercise, PerStudent }

/// <summary>One exercise of a student, as its process rendered it (or why it did not).</summary>
public sealed record StudentOutcome(string Id, string StudentName, ExerciseChecker.RenderOutcome Render);

/// <summary>
/// Runs a student's exercises in worker processes (GradingWorker, sandboxed by <see cref="Sandbox"/>): a wall-clock
/// timeout and a memory cap that nothing the student does can reset, killed (with everything they started) when they
/// overrun, and nothing shared with the next run. A process that dies — stack overflow, access violation,
/// Environment.Exit, out of memory, killed for hanging — or breaks the protocol costs only the exercise it was on,
/// which fails with the reason. The worker answers on a pipe of its own (<see cref="ChannelReader"/>), never on its
/// standard output, which is the student's and is only drained (its first few KB kept).
/// </summary>
public sealed class StudentProcesses(string? assemblyPath, IsolationLimits limits, Isolation isolation, bool alone = false)
{
    const int StderrKept = 64 * 1024, StdoutKept = 8 * 1024;

    /// <summary>At most this many ids from a student's assembly, each at most <see cref="MaxIdLength"/> characters.</summary>
    const int MaxIds = 1000, MaxIdLength = 200;

    /// <summary>The ids the student's assembly marks with [Exercise], as the first process found them.</summary>
    public IReadOnlyList<string> MarkedIds { get; private set; } = [];

    /// <summary>The start of what the student's code printed (standard output, then standard error, of each process), for the report.</summary>
    public string Output { get { lock (output) return output.ToString(); } }

    readonly StringBuilder output = new();

    /// <summary>Renders <paramref name="ids"/> in order, calling <paramref name="done"/> as each one finishes.</summary>
    /// <exception cref="UserError">The student's assembly cannot be loaded.</exception>
    /// <exception cref="EnvironmentError">This machine cannot render offscreen.</exception>
    public void Run(IReadOnlyList<SceneInfo> exercises, Action<StudentOutcome> done)
    {
        TemporaryFolders.RemoveStale();
        string root = TemporaryFolders.Create();
        Interrupt.TrackFolder(root);
        try
        {
            var pending = new List<SceneInfo>(exercises);
            int run = 0;
            while (pending.Count > 0)
            {
                var batch = isolation == Isolation.PerExercise ? [pending[0]] : pending.ToList();
                RunOnce(batch, Path.Combine(root, $"run-{run++}"), outcome =>
                {
                    pending.RemoveAll(e => e.Id == outcome.Id);
                    done(outcome);
                });
            }
        }
        finally
        {
            TemporaryFolders.Delete(root);
            Interrupt.UntrackFolder(root);
        }
    }

    /// <summary>Where the worker's protocol stands: what it may send next.</summary>
    enum Phase { Starting, Loading, Between, InExercise }

    /// <summary>One worker for <paramref name="batch"/>; reports at least one of them (the one it died on, if it died).</summary>
    void RunOnce(List<SceneInfo> batch, string folder, Action<StudentOutcome> done)
    {
        Directory.CreateDirectory(folder);
        var job = new WorkerJob(ExerciseChecker.Width, ExerciseChecker.Height,
            [.. batch.Select(e => JobExercise.Of(e.Id, e.GoldenFrames.Distinct().Order().ToArray(), e.Script))]);
        var (process, channel) = Start(folder);
        using var _ = process;
        using var __ = channel;
        Interrupt.Track(process);
        var messages = new BlockingCollection<object?>(boundedCapacity: 4); // (message, pixels), a violation, or null at the end
        StringBuilder stdoutKept = new(), stderrKept = new();
        // Threads of their own, not the pool's: each blocks on a pipe for as long as the worker lives, and many workers
        // run at once.
        var readers = new[]
        {
            Blocking(() => ReadChannel(new ChannelReader(new BufferedStream(channel, 1 << 16), ExerciseChecker.Width * ExerciseChecker.Height * 4), messages)),
            Blocking(() => Drain(process.StandardOutput.BaseStream, stdoutKept, StdoutKept)),
            Blocking(() => Drain(process.StandardError.BaseStream, stderrKept, StderrKept)),
            Blocking(() =>
            {
                // The job may be larger than a pipe holds: written beside the watch, which must not wait for it.
                try { process.StandardInput.WriteLine(JsonSerializer.Serialize(job)); process.StandardInput.Flush(); }
                catch (IOException) { } // the worker is gone already: its exit says why
            }),
        };

        int next = 0;
        var phase = Phase.Starting;
        SceneInfo? current = null;
        string? currentStudent = null, killedBecause = null;
        bool timedOut = false;
        var frames = new Dictionary<int, RgbaImage>();
        bool channelEnded = false;
        // The clock is restarted only by an exercise's start, which comes once per exercise, in the job's order: no
        // message, however many, can give the student more than its time. The watch below runs whatever arrives.
        var clock = Stopwatch.StartNew();
        var deadline = limits.Timeout + IsolationLimits.StartupAllowance;
        var endedAt = TimeSpan.Zero;
        Stopwatch? exited = null;
        try
        {
            while (true)
            {
                if (!channelEnded && messages.TryTake(out var item, 50))
                {
                    try
                    {
                        switch (item)
                        {
                            case null:
                                channelEnded = true;
                                endedAt = clock.Elapsed;
                                break;
                            case ProtocolViolation violation:
                                throw violation;
                            case (WorkerMessage message, byte[] pixels):
                                Frame(message, pixels);
                                break;
                            case (WorkerMessage message, null):
                                Handle(message);
                                break;
                        }
                    }
                    catch (ProtocolViolation violation)
                    {
                        killedBecause = $"grader protocol violated: {violation.Message}";
                        break;
                    }
                }
                else if (!channelEnded && process.HasExited && messages.Count == 0)
                {
                    // Gone, though the channel is not closed (a copy of its write end elsewhere): what it sent is read.
                    exited ??= Stopwatch.StartNew();
                    if (exited.Elapsed > TimeSpan.FromSeconds(1)) channelEnded = true;
                }
                else if (channelEnded)
                {
                    if (process.WaitForExit(50)) break;
                    // The channel is closed but the process goes on: the rest of its time, and a few seconds more once
                    // every exercise is done.
                    if (current == null && clock.Elapsed - endedAt > TimeSpan.FromSeconds(5)) break;
                }
                if (clock.Elapsed > deadline)
                {
                    timedOut = true;
                    killedBecause = current != null
                        ? $"timed out: no result after {Seconds(limits.Timeout)} s (a loop that never ends in Initialize, Update or Render?)"
                        : $"timed out: the student's code did not start within {Seconds(deadline)} s (a static constructor or module initializer that never ends?)";
                    break;
                }
                if (ResidentBytes(process.Id) > limits.ProcessLimitBytes)
                {
                    killedBecause = $"used more than {limits.ProcessLimitBytes / (1024 * 1024)} MB of memory (allocating without end?); the process was stopped";
                    break;
                }
            }
        }
        finally
        {
            Kill(process);
            process.WaitForExit();
            Interrupt.Untrack(process);
            messages.CompleteAdding();
            // What the student started without a sandbox may hold its output open: its pipes are not waited for long.
            Task.WaitAll(readers, TimeSpan.FromSeconds(2));
            lock (output)
            lock (stdoutKept)
            lock (stderrKept)
                if (output.Length < StderrKept) output.Append(stdoutKept).Append(stderrKept);
        }

        if (current == null && next == batch.Count) return;
        // The process ended (or was stopped) before every exercise was done: the one it was on fails; so does the
        // first one when nothing at all got done, so that a student whose process dies at start-up cannot loop.
        var victim = current ?? (next == 0 ? batch[0] : null);
        if (victim == null) return;
        string reason;
        lock (stderrKept) reason = killedBecause ?? CrashReason(process.ExitCode, stderrKept.ToString());
        WaitIfInterrupted(process.ExitCode);
        done(new(victim.Id, currentStudent ?? "", new(null, reason, timedOut ? Outcome.TimedOut : Outcome.Crashed)));

        void Handle(WorkerMessage message)
        {
            switch (message.Event)
            {
                case Events.Ready when phase == Phase.Starting:
                    phase = Phase.Loading;
                    break;
                case Events.Environment when phase == Phase.Starting:
                    throw new EnvironmentError($"the student's process cannot render offscreen{(limits.Unsandboxed ? "" : " in its sandbox")}: {OneLine(message.Failure)}");
                case Events.Refused when phase == Phase.Loading:
                    throw new UserError(OneLine(message.Failure));
                case Events.Marked when phase == Phase.Loading:
                    var ids = message.Ids ?? [];
                    if (ids.Length > MaxIds || ids.Any(id => id.Length > MaxIdLength))
                        throw new ProtocolViolation($"more than {MaxIds} ids, or an id longer than {MaxIdLength} characters");
                    if (MarkedIds.Count == 0) MarkedIds = ids;
                    phase = Phase.Between;
                    break;
                case Events.Start when phase == Phase.Between && next < batch.Count && message.Id == batch[next].Id:
                    (current, currentStudent, phase) = (batch[next], Bounded(message.Student), Phase.InExercise);
                    frames.Clear();
                    clock.Restart();
                    deadline = limits.Timeout;
                    break;
                case Events.Result when phase == Phase.InExercise && message.Id == current!.Id:
                    var wanted = current.GoldenFrames.Distinct().Order().ToArray();
                    if (message.Failure == null && wanted.FirstOrDefault(f => !frames.ContainsKey(f), -1) is var missing and >= 0)
                        throw new ProtocolViolation($"the result of {current.Id} came without frame {missing}");
                    var outcome = message.Failure != null
                        ? new ExerciseChecker.RenderOutcome(null, OneLine(message.Failure), message.Kind switch
                        {
                            // What the worker says a failure counts as (it cannot make one a PASS): no class marked, or a
                            // class that ran and was wrong (an OpenGL error) or cannot be used; anything else is a crash.
                            FailureKinds.NotSubmitted => Outcome.NotSubmitted,
                            FailureKinds.Fail => Outcome.Fail,
                            _ => Outcome.Crashed,
                        })
                        : new ExerciseChecker.RenderOutcome([.. wanted.Select(f => (f, frames[f]))], null);
                    done(new(current.Id, currentStudent ?? "", outcome));
                    (current, currentStudent, phase) = (null, null, Phase.Between);
                    next++;
                    clock.Restart();
                    deadline = limits.Timeout + IsolationLimits.StartupAllowance;
                    break;
                default:
                    throw new ProtocolViolation($"'{message.Event}' for '{Bounded(message.Id)}' was not expected {(current != null ? $"during {current.Id}" : "here")}");
            }
        }

        void Frame(WorkerMessage message, byte[] pixels)
        {
            if (phase != Phase.InExercise || message.Id != current!.Id)
                throw new ProtocolViolation($"a frame of '{Bounded(message.Id)}' outside its exercise");
            if (!current.GoldenFrames.Contains(message.Frame) || frames.ContainsKey(message.Frame))
                throw new ProtocolViolation($"frame {message.Frame} of {current.Id} was not asked for, or came twice");
            frames[message.Frame] = new RgbaImage(ExerciseChecker.Width, ExerciseChecker.Height, pixels);
        }
    }

    static Task Blocking(Action action) => Task.Factory.StartNew(action, CancellationToken.None, TaskCreationOptions.LongRunning, TaskScheduler.Default);

    static string OneLine(string? text) => ExitCodes.OneLine(text ?? "(no reason given)");

    static string? Bounded(string? text) => text == null ? null : MessageText.OneLine(text, 200);

    static void ReadChannel(ChannelReader reader, BlockingCollection<object?> messages)
    {
        try
        {
            while (reader.Read() is { } message)
                if (!TryAdd(messages, message)) return;
            TryAdd(messages, null);
        }
        catch (ProtocolViolation violation) { TryAdd(messages, violation); }
        catch (IOException) { TryAdd(messages, null); }
    }

    static bool TryAdd(BlockingCollection<object?> messages, object? item)
    {
        try { messages.Add(item); return true; }
        catch (InvalidOperationException) { return false; } // the watch is over
    }

    /// <summary>
    /// The workers are started one at a time: the pipe's write end is inheritable only between its creation and the
    /// start, so no other student's process (started beside this one) can inherit it.
    /// </summary>
    static readonly Lock StartLock = new();

    (Process Process, AnonymousPipeServerStream Channel) Start(string folder)
    {
        lock (StartLock)
        {
            var channel = new AnonymousPipeServerStream(PipeDirection.In, HandleInheritability.Inheritable);
            // .NET makes both ends inheritable; our read end must not reach the next student's process.
            if (OperatingSystem.IsLinux()) _ = SetDescriptorFlags((int)channel.SafePipeHandle.DangerousGetHandle(), SetFd, CloseOnExec);
            try
            {
                // Without bubblewrap the command line has said so already (CheckCommand); here it runs the worker as it can.
                bool unsandboxed = limits.Unsandboxed || Sandbox.Unavailable != null;
                var start = Sandbox.Worker(assemblyPath ?? CheckCommand.StarterAssemblyPath, alone, channel.GetClientHandleAsString(), unsandboxed, (long)limits.MemoryMegabytes * 1024 * 1024);
                start.WorkingDirectory = folder;
                if (unsandboxed) start.Environment["TMPDIR"] = folder;
                start.RedirectStandardInput = start.RedirectStandardOutput = start.RedirectStandardError = true;
                var process = Process.Start(start) ?? throw new EnvironmentError($"cannot start {start.FileName}");
                return (process, channel);
            }
            catch (System.ComponentModel.Win32Exception e)
            {
                channel.Dispose();
                throw new EnvironmentError($"cannot start the student's process: {e.Message}");
            }
            finally
            {
                channel.DisposeLocalCopyOfClientHandle();
            }
        }
    }

    const int SetFd = 2, CloseOnExec = 1; // F_SETFD, FD_CLOEXEC (Linux)

    [DllImport("libc", EntryPoint = "fcntl", SetLastError = true)]
    static extern int SetDescriptorFlags(int fd, int command, int flags);

    /// <summary>Keeps the start of one of the worker's output streams and reads past the rest.</summary>
    static void Drain(Stream stream, StringBuilder kept, int limit)
    {
        var buffer = new byte[1 << 16];
        try
        {
            for (int n; (n = stream.Read(buffer, 0, buffer.Length)) > 0;)
                lock (kept)
                    if (kept.Length < limit) kept.Append(Encoding.UTF8.GetString(buffer, 0, Math.Min(n, limit - kept.Length)));
        }
        catch (IOException) { } // closed under us: the process is gone
    }

    /// <summary>
    /// A worker that ended by SIGINT or SIGTERM was most likely hit by the Ctrl+C that is stopping us too (sent to the
    /// whole process group): our own handler is about to print one line and exit, and no FAIL line may come first.
    /// </summary>
    static void WaitIfInterrupted(int exitCode)
    {
        if (exitCode is not (128 + 2 or 128 + 15)) return;
        var waited = Stopwatch.StartNew();
        while (waited.Elapsed < TimeSpan.FromSeconds(2) && !Interrupt.Stopping) Thread.Sleep(10);
        if (Interrupt.Stopping) Thread.Sleep(Timeout.Infinite); // the handler exits the process
    }

    /// <summary>Why a student's process ended early, from its exit code and what the runtime printed.</summary>
    public static string CrashReason(int exitCode, string stderr)
    {
        string? at = FirstFrame(stderr);
        string where = at != null ? $" (in {at})" : "";
        if (stderr.Contains("Stack overflow.", StringComparison.Ordinal))
            return $"stack overflow: the process crashed{where} (a recursion that never ends?)";
        if (Regex.Match(stderr, @"(?m)^(?:Unhandled exception\.|Fatal error\.)\s*(?<type>[\w.]+)(?::\s*(?<message>[^\r\n]*))?") is { Success: true } m)
        {
            string type = m.Groups["type"].Value.Split('.')[^1];
            string kind = type switch
            {
                "AccessViolationException" => "access violation",
                "OutOfMemoryException" => "out of memory",
                _ => $"unhandled {type}",
            };
            return $"{kind}: the process crashed{where}: {ExitCodes.OneLine(m.Groups["message"].Value)}".TrimEnd(' ', ':');
        }
        if (stderr.Contains("Out of memory.", StringComparison.Ordinal))
            return "out of memory: the process crashed";
        if (exitCode > 128 && exitCode < 128 + 65)
            return $"the process crashed with signal {SignalName(exitCode - 128)}{where}";
        return $"the process exited with code {exitCode} before its frames were rendered (Environment.Exit in the scene?)";
    }

    /// <summary>The first "   at Type.Method(...)" line of a trace that is not the runtime's own.</summary>
    static string? FirstFrame(string stderr)
    {
        foreach (Match m in Regex.Matches(stderr, @"(?m)^\s+at (?<method>[^\s(]+)\("))
        {
            string method = m.Groups["method"].Value;
            if (method.StartsWith("System.", StringComparison.Ordinal) || method.StartsWith("GameFramework.", StringComparison.Ordinal)
                || method.StartsWith("OpenTK.", StringComparison.Ordinal) || method.StartsWith("GameApplication.Grading.", StringComparison.Ordinal)
                || method.StartsWith("Microsoft.", StringComparison.Ordinal))
                continue;
            var parts = method.Split('.');
            return parts.Length >= 2 ? $"{parts[^2]}.{parts[^1]}" : method;
        }
        return null;
    }

    static string SignalName(int signal) => signal switch
    {
        4 => "SIGILL", 6 => "SIGABRT", 7 => "SIGBUS", 8 => "SIGFPE", 9 => "SIGKILL (killed from outside, perhaps for memory)",
        11 => "SIGSEGV (an access violation)", 15 => "SIGTERM",
        _ => signal.ToString(CultureInfo.InvariantCulture),
    };

    /// <summary>
    /// The resident memory of the process and of everything below it (the sandbox, the worker in it, whatever the
    /// student started): from /proc, 0 where there is none (the managed heap's limit still holds).
    /// </summary>
    static long ResidentBytes(int root)
    {
        long total = 0;
        var pending = new Stack<int>([root]);
        for (int seen = 0; pending.Count > 0 && seen < 4096; seen++)
        {
            int pid = pending.Pop();
            try
            {
                var fields = File.ReadAllText($"/proc/{pid}/statm").Split(' ');
                total += long.Parse(fields[1], CultureInfo.InvariantCulture) * Environment.SystemPageSize;
                foreach (var task in Directory.EnumerateDirectories($"/proc/{pid}/task"))
                    foreach (var child in File.ReadAllText(Path.Combine(task, "children")).Split(' ', StringSplitOptions.RemoveEmptyEntries))
                        pending.Push(int.Parse(child, CultureInfo.InvariantCulture));
            }
            catch (Exception e) when (e is IOException or UnauthorizedAccessException or FormatException or IndexOutOfRangeException) { } // gone already, or not Linux
        }
        return total;
    }

    static void Kill(Process process)
    {
        try { if (!process.HasExited) process.Kill(entireProcessTree: true); }
        catch (Exception e) when (e is InvalidOperationException or System.ComponentModel.Win32Exception) { } // exited meanwhile
    }

    static string Seconds(TimeSpan t) => t.TotalSeconds.ToString("0.###", CultureInfo.InvariantCulture);
}
