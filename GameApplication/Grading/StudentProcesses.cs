using System.Collections.Concurrent;
using System.Diagnostics;
using System.Globalization;
using System.Text;
using System.Text.Json;
using System.Text.RegularExpressions;
using GameApplication.Cli;
using GameFramework;
using GameFramework.Imaging;

namespace GameApplication.Grading;

/// <summary>How a student's code is fenced in: the wall-clock time an exercise may take and the memory its process may use.</summary>
/// <param name="Timeout">Per exercise, from its start to its last frame; the process is killed after it.</param>
/// <param name="MemoryMegabytes">The managed heap's hard limit (an allocation beyond it throws OutOfMemoryException);
/// the whole process (with the GL driver's memory) is killed above twice this.</param>
public sealed record IsolationLimits(TimeSpan Timeout, int MemoryMegabytes)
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
/// Runs a student's exercises in child processes (<see cref="CheckWorker"/>): a fresh temporary working folder each,
/// a wall-clock timeout and a memory cap, killed (with anything they started) when they overrun, and nothing shared
/// with the next run. A process that dies — stack overflow, access violation, Environment.Exit, out of memory,
/// killed for hanging — costs only the exercise it was rendering, which fails with the reason.
/// </summary>
public sealed class StudentProcesses(string? assemblyPath, IsolationLimits limits, Isolation isolation)
{
    const int StderrKept = 64 * 1024;

    /// <summary>The ids the student's assembly marks with [Exercise], as the first process found them.</summary>
    public IReadOnlyList<string> MarkedIds { get; private set; } = [];

    /// <summary>Renders <paramref name="ids"/> in order, calling <paramref name="done"/> as each one finishes.</summary>
    /// <exception cref="UserError">The student's assembly cannot be loaded.</exception>
    /// <exception cref="EnvironmentError">This machine cannot render offscreen.</exception>
    public void Run(IReadOnlyList<string> ids, Action<StudentOutcome> done)
    {
        string root = Path.Combine(Path.GetTempPath(), $"opengl1x-check-{Environment.ProcessId}-{Guid.NewGuid():N}");
        Interrupt.TrackFolder(root);
        try
        {
            var pending = new List<string>(ids);
            int run = 0;
            while (pending.Count > 0)
            {
                var batch = isolation == Isolation.PerExercise ? [pending[0]] : pending.ToList();
                RunOnce(batch, Path.Combine(root, $"run-{run++}"), outcome =>
                {
                    pending.Remove(outcome.Id);
                    done(outcome);
                });
            }
        }
        finally
        {
            DeleteFolder(root);
            Interrupt.UntrackFolder(root);
        }
    }

    /// <summary>One child process for <paramref name="ids"/>; reports at least one of them (the one it died on, if it died).</summary>
    void RunOnce(List<string> ids, string folder, Action<StudentOutcome> done)
    {
        string work = Path.Combine(folder, "work"), frames = Path.Combine(folder, "frames");
        Directory.CreateDirectory(work);
        Directory.CreateDirectory(frames);
        using var process = Start(ids, work, frames);
        Interrupt.Track(process);
        var lines = new BlockingCollection<string?>();
        var stderr = new StringBuilder();
        var readers = new[]
        {
            Task.Run(() => { for (string? line; (line = process.StandardOutput.ReadLine()) != null;) lines.Add(line); lines.Add(null); }),
            Task.Run(() => Drain(process.StandardError, stderr)),
        };

        var remaining = new List<string>(ids);
        string? current = null, currentStudent = null, killedBecause = null;
        bool timedOut = false;
        var clock = Stopwatch.StartNew();
        var deadline = limits.Timeout + IsolationLimits.StartupAllowance;
        try
        {
            while (true)
            {
                if (lines.TryTake(out var line, 100))
                {
                    if (line == null) break;
                    var message = Parse(line);
                    if (message == null) continue;
                    switch (message.Event)
                    {
                        case WorkerMessage.Marked:
                            if (MarkedIds.Count == 0) MarkedIds = message.Ids ?? [];
                            break;
                        case WorkerMessage.Fatal:
                            throw message.Environment ? new EnvironmentError(message.Failure ?? "cannot render") : new UserError(message.Failure ?? "cannot load the assembly");
                        case WorkerMessage.Start when message.Id != null && remaining.Contains(message.Id):
                            (current, currentStudent) = (message.Id, message.Student);
                            clock.Restart();
                            deadline = limits.Timeout;
                            break;
                        case WorkerMessage.Result when message.Id != null && message.Id == current:
                            remaining.Remove(current);
                            done(new(current, message.Student ?? "", message.Failure != null
                                ? new(null, message.Failure, message.Kind)
                                : ReadFrames(frames, current, message.Frames ?? [])));
                            (current, currentStudent) = (null, null);
                            clock.Restart();
                            deadline = limits.Timeout + IsolationLimits.StartupAllowance;
                            break;
                    }
                    continue;
                }
                if (clock.Elapsed > deadline)
                {
                    timedOut = true;
                    killedBecause = current != null
                        ? $"timed out: no result after {Seconds(limits.Timeout)} s (a loop that never ends in Initialize, Update or Render?)"
                        : $"timed out: the student's code did not start within {Seconds(deadline)} s (a static constructor or module initializer that never ends?)";
                    break;
                }
                if (ResidentBytes(process) > limits.ProcessLimitBytes)
                {
                    killedBecause = $"used more than {limits.ProcessLimitBytes / (1024 * 1024)} MB of memory (allocating without end?); the process was stopped";
                    break;
                }
            }
        }
        finally
        {
            if (!process.WaitForExit(killedBecause == null ? 5000 : 0)) Kill(process);
            process.WaitForExit();
            Interrupt.Untrack(process);
            Task.WaitAll(readers, TimeSpan.FromSeconds(5));
        }

        if (remaining.Count == 0) return;
        // The process ended (or was stopped) before every exercise was done: the one it was on fails; so does the
        // first one when nothing at all got done, so that a student whose process dies at start-up cannot loop.
        string? victim = current ?? (remaining.Count == ids.Count ? remaining[0] : null);
        if (victim == null) return;
        string reason = killedBecause ?? CrashReason(process.ExitCode, stderr.ToString());
        done(new(victim, currentStudent ?? "", new(null, reason, timedOut ? Outcome.TimedOut : Outcome.Crashed)));
    }

    Process Start(List<string> ids, string work, string frames)
    {
        var start = WorkerStartInfo();
        start.ArgumentList.Add(CheckWorker.CommandName);
        foreach (var id in ids) start.ArgumentList.Add(id);
        if (assemblyPath != null) { start.ArgumentList.Add("--assembly"); start.ArgumentList.Add(Path.GetFullPath(assemblyPath)); }
        start.ArgumentList.Add("--frames");
        start.ArgumentList.Add(frames);
        start.WorkingDirectory = work;
        start.RedirectStandardInput = start.RedirectStandardOutput = start.RedirectStandardError = true;
        start.UseShellExecute = false;
        // A managed heap with a hard limit: an allocation past it throws OutOfMemoryException in the student's code.
        start.Environment["DOTNET_GCHeapHardLimit"] = ((long)limits.MemoryMegabytes * 1024 * 1024).ToString("x", CultureInfo.InvariantCulture);
        start.Environment["TMPDIR"] = work;
        // A crash is an expected outcome here, not something to dump and report.
        start.Environment["DOTNET_DbgEnableMiniDump"] = "0";
        start.Environment["DOTNET_EnableCrashReport"] = "0";
        return Process.Start(start) ?? throw new EnvironmentError($"cannot start {start.FileName}");
    }

    /// <summary>The application itself: its own executable, or <c>dotnet GameApplication.dll</c> (under <c>dotnet run</c>, tests).</summary>
    static ProcessStartInfo WorkerStartInfo()
    {
        string application = typeof(Program).Assembly.Location;
        string? host = Environment.ProcessPath;
        if (host != null && Path.GetFileNameWithoutExtension(host) == Path.GetFileNameWithoutExtension(application))
            return new ProcessStartInfo(host);
        string dotnet = host != null && Path.GetFileNameWithoutExtension(host) == "dotnet" ? host
            : Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") is { Length: > 0 } path ? path : "dotnet";
        var start = new ProcessStartInfo(dotnet);
        start.ArgumentList.Add(application);
        return start;
    }

    static ExerciseChecker.RenderOutcome ReadFrames(string folder, string id, int[] frames)
    {
        var images = new List<(int, RgbaImage)>();
        foreach (var frame in frames)
        {
            string path = CheckWorker.FramePath(folder, id, frame);
            var pixels = File.Exists(path) ? File.ReadAllBytes(path) : [];
            if (pixels.Length != ExerciseChecker.Width * ExerciseChecker.Height * 4)
                return new(null, $"frame {frame} is missing from the student's process (its files were changed?)");
            images.Add((frame, new RgbaImage(ExerciseChecker.Width, ExerciseChecker.Height, pixels)));
        }
        return new(images, null);
    }

    static WorkerMessage? Parse(string line)
    {
        if (!line.StartsWith('{')) return null;
        try { return JsonSerializer.Deserialize<WorkerMessage>(line); }
        catch (JsonException) { return null; }
    }

    /// <summary>Keeps the start of the child's standard error (where a crash is described) and reads past the rest.</summary>
    static void Drain(StreamReader reader, StringBuilder kept)
    {
        var buffer = new char[8192];
        for (int n; (n = reader.Read(buffer, 0, buffer.Length)) > 0;)
            lock (kept)
                if (kept.Length < StderrKept) kept.Append(buffer, 0, Math.Min(n, StderrKept - kept.Length));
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

    static long ResidentBytes(Process process)
    {
        try
        {
            // /proc/PID/statm: size resident shared ... in pages.
            var fields = File.ReadAllText($"/proc/{process.Id}/statm").Split(' ');
            return long.Parse(fields[1], CultureInfo.InvariantCulture) * Environment.SystemPageSize;
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or FormatException or IndexOutOfRangeException)
        {
            return 0; // gone already, or not Linux: the heap limit still holds
        }
    }

    static void Kill(Process process)
    {
        try { process.Kill(entireProcessTree: true); }
        catch (Exception e) when (e is InvalidOperationException or System.ComponentModel.Win32Exception) { } // exited meanwhile
    }

    static void DeleteFolder(string folder)
    {
        try { if (Directory.Exists(folder)) Directory.Delete(folder, recursive: true); }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException) { } // a student's process may still hold a file
    }

    static string Seconds(TimeSpan t) => t.TotalSeconds.ToString("0.###", CultureInfo.InvariantCulture);
}
