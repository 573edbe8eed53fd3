using System.Diagnostics;
using GameApplication.Overlay;

namespace GameApplication.WindowExtras;

/// <summary>
/// F10: opens the running scene's source at its line in the student's editor — <c>$VISUAL</c>, else <c>$EDITOR</c>,
/// else the platform's opener (xdg-open on Linux when installed, open on macOS, the default application on
/// Windows). The editor is started as a process of its own, without a shell: the path is one argument, never parsed
/// as a command line, and the window does not wait for it. With no editor the on-screen notice says what to set.
/// </summary>
internal sealed class SourceEditor
{
    public const string Key = "F10";

    /// <summary>Reads an environment variable (the process's own by default; tests pass theirs).</summary>
    public Func<string, string?> Environment { get; init; } = System.Environment.GetEnvironmentVariable;

    /// <summary>Whether a program is on the PATH (the platform openers are used only where installed).</summary>
    public Func<string, bool> OnPath { get; init; } = IsOnPath;

    /// <summary>The command that opens <paramref name="file"/> at <paramref name="line"/>, or null when nothing is set to open it.</summary>
    public ProcessStartInfo? Command(string file, int line)
    {
        foreach (var variable in new[] { "VISUAL", "EDITOR" })
        {
            // "code -w" or "emacsclient -n": the program and its own options, split at spaces (there is no shell to ask).
            var words = (Environment(variable) ?? "").Split(' ', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries);
            if (words.Length == 0) continue;
            var start = new ProcessStartInfo(words[0]) { UseShellExecute = false };
            foreach (var option in words[1..]) start.ArgumentList.Add(option);
            foreach (var argument in AtLine(words[0], file, line)) start.ArgumentList.Add(argument);
            return start;
        }
        if (OperatingSystem.IsWindows()) return new ProcessStartInfo(file) { UseShellExecute = true }; // the file's default application
        string? opener = OperatingSystem.IsMacOS() ? "open" : OperatingSystem.IsLinux() ? "xdg-open" : null;
        if (opener == null || !OnPath(opener)) return null;
        var open = new ProcessStartInfo(opener) { UseShellExecute = false };
        open.ArgumentList.Add(file); // an opener knows no line
        return open;
    }

    /// <summary>The arguments that open a file at a line: `--goto file:line` for VS Code and its kin, `file:line` for
    /// Sublime Text and Zed, and `+line file` for the rest (vi, vim, nvim, nano, emacs, micro, gedit, kak).</summary>
    static string[] AtLine(string program, string file, int line)
    {
        string name = Path.GetFileNameWithoutExtension(program).ToLowerInvariant();
        string at = line.ToString(System.Globalization.CultureInfo.InvariantCulture);
        return name switch
        {
            "code" or "code-insiders" or "codium" or "cursor" => ["--goto", $"{file}:{at}"],
            "subl" or "sublime_text" or "zed" => [$"{file}:{at}"],
            _ => [$"+{at}", file],
        };
    }

    /// <summary>Starts the editor on <paramref name="source"/> and says on screen what happened.</summary>
    public void Open(SourceLocation? source, OnScreenNotice notice)
    {
        string said = Start(source);
        notice.Show(said);
        Console.WriteLine(said);
    }

    string Start(SourceLocation? source)
    {
        if (source == null) return "this scene's source is not in the repository: no file to open";
        var command = Command(source.FullPath, source.Line);
        if (command == null) return $"{Key}: set $VISUAL or $EDITOR (e.g. export EDITOR=nano) to open {source}";
        try
        {
            using var process = Process.Start(command); // not waited for: the window goes on while the editor runs
            return $"opening {source} in {Path.GetFileName(command.FileName)}";
        }
        catch (Exception e) when (e is System.ComponentModel.Win32Exception or InvalidOperationException or IOException)
        {
            return $"cannot start '{command.FileName}' to open {source}: {e.Message}";
        }
    }

    static bool IsOnPath(string program) =>
        (System.Environment.GetEnvironmentVariable("PATH") ?? "").Split(Path.PathSeparator, StringSplitOptions.RemoveEmptyEntries)
            .Any(folder => File.Exists(Path.Combine(folder, program)));
}
