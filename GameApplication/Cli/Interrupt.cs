using System.Collections.Concurrent;
using System.Diagnostics;
using System.Runtime.InteropServices;
using GameFramework;
using GameHosting;

namespace GameApplication.Cli;

/// <summary>
/// Ctrl+C (SIGINT) and SIGTERM stop every command at once, wherever it is (a long render inside a scene's
/// Update loop, the window, a check waiting for a student's process, a bench cell): the student processes of a
/// check are killed, temporary folders and half-written files are deleted (a PNG is only ever renamed into place
/// complete), one line is printed and the process exits with 130 (143 for SIGTERM).
/// </summary>
public static class Interrupt
{
    static readonly ConcurrentDictionary<Process, byte> Children = new();
    static readonly ConcurrentDictionary<string, byte> Folders = new();
    static readonly List<PosixSignalRegistration> Registrations = [];

    /// <summary>Installs the handlers for this process (the command line's Main; tests run commands without them).</summary>
    public static void Install()
    {
        Registrations.Add(PosixSignalRegistration.Create(PosixSignal.SIGINT, context => Stop(context, ExitCodes.Interrupted)));
        Registrations.Add(PosixSignalRegistration.Create(PosixSignal.SIGTERM, context => Stop(context, 128 + 15)));
    }

    /// <summary>A child process to kill when the user interrupts (a student's exercises).</summary>
    public static void Track(Process child) => Children[child] = 0;
    public static void Untrack(Process child) => Children.TryRemove(child, out _);

    /// <summary>A temporary folder to delete when the user interrupts.</summary>
    public static void TrackFolder(string folder) => Folders[folder] = 0;
    public static void UntrackFolder(string folder) => Folders.TryRemove(folder, out _);

    /// <summary>True once Ctrl+C or SIGTERM is being handled: the process is about to exit, and nothing else should report.</summary>
    public static bool Stopping => Volatile.Read(ref stopping);

    static bool stopping;

    static void Stop(PosixSignalContext context, int exitCode)
    {
        context.Cancel = true; // the exit below is ours, after the clean-up
        Volatile.Write(ref stopping, true);
        foreach (var child in Children.Keys)
        {
            try { child.Kill(entireProcessTree: true); }
            catch (Exception e) when (e is InvalidOperationException or System.ComponentModel.Win32Exception) { } // already gone
        }
        foreach (var folder in Folders.Keys)
        {
            try { Directory.Delete(folder, recursive: true); }
            catch (Exception e) when (e is IOException or UnauthorizedAccessException) { } // best effort: we are stopping
        }
        AtomicFile.DeleteUnfinished();
        Console.Error.WriteLine(exitCode == ExitCodes.Interrupted ? "interrupted" : "terminated");
        Console.Out.Flush();
        Console.Error.Flush();
        // The clean-up is done; exit now, without the runtime's exit handlers: OpenTK's would close the X display
        // under the window loop's feet and hang there (seen with `window --frames`).
        ExitImmediately(exitCode);
    }

    [DllImport("libc", EntryPoint = "_exit")]
    static extern void ExitImmediately(int status);
}
