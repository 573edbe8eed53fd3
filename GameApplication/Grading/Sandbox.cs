using System.Diagnostics;
using System.Globalization;
using System.Reflection.Metadata;
using System.Reflection.PortableExecutable;
using System.Runtime.InteropServices;
using GameFramework;
using GradingWorker;

namespace GameApplication.Grading;

/// <summary>
/// How a student's worker process is started: on Linux under bubblewrap (<c>bwrap</c>, the sandbox Flatpak uses),
/// seeing only what it needs, read-only — the system (/usr, the loader's and the runtime's few files of /etc), the .NET runtime, the worker and its libraries
/// (GameFramework, OpenTK, ...), Assets and the student's assembly with its own dependencies — in namespaces of its own:
/// no network, its own process ids (every process it starts dies with it), a private /tmp, a session of its own, and a
/// clean environment. Nothing of the instructor's is there: no goldens, no GameApplication (the reference scenes), no
/// report folder, no other student. Where bwrap is missing (or not Linux) the worker runs as a plain child process.
/// </summary>
public static class Sandbox
{
    /// <summary>Where the worker and the student's files appear inside the sandbox.</summary>
    const string Grader = "/grader", Submission = "/submission";

    /// <summary>The worker's executable, beside the application (a project reference copies it there).</summary>
    static string AppFolder => AppContext.BaseDirectory;

    static readonly Lazy<string?> WhyNot = new(Probe);

    /// <summary>Null when the sandbox works on this machine; otherwise why not, in a few words.</summary>
    public static string? Unavailable => WhyNot.Value;

    /// <summary>The one line <c>check</c> prints when it cannot sandbox (and was not told <c>--no-sandbox</c>).</summary>
    public static string Warning(string why) =>
        $"warning: students' code runs unsandboxed, with your rights ({why}); install bubblewrap (apt-get install bubblewrap) to sandbox it, or pass --no-sandbox";

    static string? Probe()
    {
        if (!OperatingSystem.IsLinux()) return "the sandbox is bubblewrap, on Linux only";
        string? bwrap = FindOnPath("bwrap");
        if (bwrap == null) return "bwrap is not installed";
        var start = new ProcessStartInfo(bwrap) { RedirectStandardError = true, RedirectStandardOutput = true, UseShellExecute = false };
        foreach (var arg in SystemBinds()) start.ArgumentList.Add(arg);
        foreach (var arg in new[] { "--", "/usr/bin/true" }) start.ArgumentList.Add(arg);
        try
        {
            using var probe = Process.Start(start)!;
            string error = probe.StandardError.ReadToEnd();
            if (!probe.WaitForExit(10_000)) { probe.Kill(); return "bwrap did not start within 10 s"; }
            return probe.ExitCode == 0 ? null : $"bwrap cannot make namespaces here: {MessageText.OneLine(error, 200)}";
        }
        catch (System.ComponentModel.Win32Exception e) { return $"bwrap cannot be started: {e.Message}"; }
    }

    static string? FindOnPath(string name) =>
        (Environment.GetEnvironmentVariable("PATH") ?? "").Split(Path.PathSeparator, StringSplitOptions.RemoveEmptyEntries)
            .Select(dir => Path.Combine(dir, name)).FirstOrDefault(File.Exists);

    static readonly string[] EtcFiles = ["/etc/ld.so.cache", "/etc/ld.so.conf", "/etc/ld.so.conf.d", "/etc/alternatives", "/etc/localtime",
        "/etc/os-release", "/etc/passwd", "/etc/group", "/etc/nsswitch.conf", "/etc/drirc"];

    /// <summary>Namespaces, the system read-only, a private /tmp.</summary>
    static List<string> SystemBinds()
    {
        var args = new List<string> { "--unshare-all", "--die-with-parent", "--new-session", "--ro-bind", "/usr", "/usr" };
        // Of /etc only what the loader, the runtime and Mesa read: not the machine's secrets (CI runs this as root).
        foreach (var file in EtcFiles) args.AddRange(["--ro-bind-try", file, file]);
        // Merged /usr (Debian, Fedora): /bin, /lib, ... are links into /usr; elsewhere folders of their own.
        foreach (var top in new[] { "/bin", "/sbin", "/lib", "/lib64", "/lib32" })
        {
            var info = new DirectoryInfo(top);
            if (info.LinkTarget is { } target) args.AddRange(["--symlink", target, top]);
            else if (info.Exists) args.AddRange(["--ro-bind", top, top]);
        }
        args.AddRange(["--proc", "/proc", "--dev", "/dev", "--tmpfs", "/tmp"]);
        return args;
    }

    /// <summary>The .NET installation running us (its host and shared framework are what the worker runs on).</summary>
    static string DotnetRoot => Path.GetFullPath(Path.Combine(RuntimeEnvironment.GetRuntimeDirectory(), "..", "..", ".."));

    static string DotnetHost => Path.Combine(DotnetRoot, OperatingSystem.IsWindows() ? "dotnet.exe" : "dotnet");

    /// <summary>
    /// The command line of a worker for <paramref name="studentAssembly"/>: sandboxed unless <paramref name="unsandboxed"/>,
    /// with the pipe <paramref name="channel"/> inherited.
    /// </summary>
    /// <param name="alone">The assembly lies among other students' (one .dll per student in a class folder): it alone is bound, none of its neighbours.</param>
    public static ProcessStartInfo Worker(string studentAssembly, bool alone, string channel, bool unsandboxed, long heapLimitBytes)
    {
        var environment = new Dictionary<string, string>
        {
            // A managed heap with a hard limit: an allocation past it throws OutOfMemoryException in the student's code.
            ["DOTNET_GCHeapHardLimit"] = heapLimitBytes.ToString("x", CultureInfo.InvariantCulture),
            // A crash is an expected outcome here, not something to dump and report.
            ["DOTNET_DbgEnableMiniDump"] = "0",
            ["DOTNET_EnableCrashReport"] = "0",
            ["DOTNET_NOLOGO"] = "1",
        };
        // What the offscreen renderer is told by the one running the check (which OSMesa, how many threads).
        foreach (var key in Environment.GetEnvironmentVariables().Keys.Cast<string>())
            if (key == "OPENGL1X_OSMESA" || key.StartsWith("LP_", StringComparison.Ordinal) || key.StartsWith("GALLIUM_", StringComparison.Ordinal)
                || key.StartsWith("MESA_", StringComparison.Ordinal) || key.StartsWith("LIBGL_", StringComparison.Ordinal))
                environment[key] = Environment.GetEnvironmentVariable(key)!;

        string worker = Path.Combine(AppFolder, "GradingWorker.dll");
        if (unsandboxed)
        {
            var direct = new ProcessStartInfo(DotnetHost) { UseShellExecute = false };
            direct.ArgumentList.Add(worker);
            foreach (var arg in new[] { "--channel", channel, "--assembly", Path.GetFullPath(studentAssembly) }) direct.ArgumentList.Add(arg);
            foreach (var (key, value) in environment) direct.Environment[key] = value;
            return direct;
        }

        var args = SystemBinds();
        if (!DotnetRoot.StartsWith("/usr/", StringComparison.Ordinal)) args.AddRange(["--ro-bind", DotnetRoot, DotnetRoot]);
        if (environment.TryGetValue("OPENGL1X_OSMESA", out var osmesa) && File.Exists(osmesa) && !osmesa.StartsWith("/usr/", StringComparison.Ordinal))
            args.AddRange(["--ro-bind", osmesa, osmesa]);
        {
            foreach (var file in Closure(worker, AppFolder, excluding: ExerciseDiscovery.ReferenceAssemblies))
                args.AddRange(["--ro-bind", file, $"{Grader}/{Path.GetFileName(file)}"]);
            foreach (var extra in new[] { "GradingWorker.runtimeconfig.json", "GradingWorker.deps.json" })
                if (File.Exists(Path.Combine(AppFolder, extra))) args.AddRange(["--ro-bind", Path.Combine(AppFolder, extra), $"{Grader}/{extra}"]);
            if (Directory.Exists(Path.Combine(AppFolder, "Assets"))) args.AddRange(["--ro-bind", Path.Combine(AppFolder, "Assets"), $"{Grader}/Assets"]);
            string full = Path.GetFullPath(studentAssembly);
            foreach (var file in alone ? [full] : Closure(full, Path.GetDirectoryName(full)!, excluding: StudentExcludes))
            {
                args.AddRange(["--ro-bind", file, $"{Submission}/{Path.GetFileName(file)}"]);
                if (File.Exists(Path.ChangeExtension(file, ".pdb"))) args.AddRange(["--ro-bind", Path.ChangeExtension(file, ".pdb"), $"{Submission}/{Path.GetFileNameWithoutExtension(file)}.pdb"]);
            }
        }
        args.AddRange(["--chdir", "/tmp", "--clearenv", "--setenv", "PATH", "/usr/bin:/bin", "--setenv", "HOME", "/tmp", "--setenv", "TMPDIR", "/tmp", "--setenv", "DOTNET_ROOT", DotnetRoot]);
        foreach (var (key, value) in environment) args.AddRange(["--setenv", key, value]);
        args.AddRange(["--", DotnetHost, $"{Grader}/GradingWorker.dll", "--channel", channel, "--assembly", $"{Submission}/{Path.GetFileName(studentAssembly)}"]);

        var start = new ProcessStartInfo(FindOnPath("bwrap")!) { UseShellExecute = false };
        foreach (var arg in args) start.ArgumentList.Add(arg);
        return start;
    }

    /// <summary>The student's copies of the companion are not theirs to bring: the worker's own are bound.</summary>
    static readonly string[] StudentExcludes = ["GameApplication", "GameFramework", "GameHosting", "GradingWorker", "Math_Implementation", "OpenTK", "StbImageSharp", "StbImageWriteSharp"];

    /// <summary>
    /// <paramref name="assembly"/> and every assembly it references, directly or not, that lies in
    /// <paramref name="folder"/> (the runtime's own are in the shared framework) — read from metadata only, and only
    /// from regular files of a sane size (a FIFO named like a dependency must not block the grader).
    /// </summary>
    static List<string> Closure(string assembly, string folder, string[] excluding)
    {
        var found = new List<string>();
        var pending = new Queue<string>([assembly]);
        var seen = new HashSet<string>(StringComparer.OrdinalIgnoreCase) { Path.GetFileNameWithoutExtension(assembly) };
        while (pending.Count > 0 && found.Count < 256)
        {
            string file = pending.Dequeue();
            try { ExerciseDiscovery.CheckFile(file); }
            catch (SubmissionError) { continue; }
            found.Add(file);
            try
            {
                using var stream = File.OpenRead(file);
                using var pe = new PEReader(stream);
                if (!pe.HasMetadata) continue;
                var metadata = pe.GetMetadataReader();
                foreach (var handle in metadata.AssemblyReferences)
                {
                    string name = metadata.GetString(metadata.GetAssemblyReference(handle).Name);
                    string candidate = Path.Combine(folder, name + ".dll");
                    if (!excluding.Contains(name, StringComparer.OrdinalIgnoreCase) && seen.Add(name) && File.Exists(candidate)) pending.Enqueue(candidate);
                }
                if (File.Exists(file + ".config")) found.Add(file + ".config"); // OpenTK's dll map
            }
            catch (Exception e) when (e is BadImageFormatException or IOException or InvalidOperationException) { } // not an assembly: the worker says so
        }
        return found;
    }
}
