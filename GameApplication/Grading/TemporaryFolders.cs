using System.Globalization;

namespace GameApplication.Grading;

/// <summary>
/// The grader's temporary folders, <c>opengl1x-check-PID-GUID</c> in the system's temporary folder. A run that was
/// killed (SIGKILL, a power cut) cannot delete its own; the next run deletes those whose process is gone — and only
/// those: checks of other copies of the companion may be running beside this one.
/// </summary>
public static class TemporaryFolders
{
    const string Prefix = "opengl1x-check-";

    public static string Create()
    {
        string folder = Path.Combine(Path.GetTempPath(), $"{Prefix}{Environment.ProcessId.ToString(CultureInfo.InvariantCulture)}-{Guid.NewGuid():N}");
        Directory.CreateDirectory(folder);
        return folder;
    }

    /// <summary>Deletes the folders of runs whose process no longer exists.</summary>
    public static void RemoveStale()
    {
        IEnumerable<string> folders;
        try { folders = Directory.EnumerateDirectories(Path.GetTempPath(), Prefix + "*").ToList(); }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException) { return; }
        foreach (var folder in folders)
        {
            string rest = Path.GetFileName(folder)[Prefix.Length..];
            int dash = rest.IndexOf('-', StringComparison.Ordinal);
            if (dash <= 0 || !int.TryParse(rest[..dash], NumberStyles.None, CultureInfo.InvariantCulture, out int pid)) continue;
            if (IsRunning(pid)) continue;
            Delete(folder);
        }
    }

    /// <summary>Whether a process <paramref name="pid"/> exists (a reused id keeps a stale folder: the safe side).</summary>
    static bool IsRunning(int pid)
    {
        if (OperatingSystem.IsLinux()) return Directory.Exists($"/proc/{pid.ToString(CultureInfo.InvariantCulture)}");
        try { using var process = System.Diagnostics.Process.GetProcessById(pid); return !process.HasExited; }
        catch (Exception e) when (e is ArgumentException or InvalidOperationException) { return false; }
    }

    public static void Delete(string folder)
    {
        try { if (Directory.Exists(folder)) Directory.Delete(folder, recursive: true); }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException) { } // another user's, or a student's process still holds a file
    }
}
