using System.Collections.Concurrent;

namespace GameHosting;

/// <summary>
/// Writes a file under a temporary name in the same folder and renames it into place, so that a reader (or an
/// instructor after Ctrl+C) never finds a half-written file under the real name. The temporary files of writes
/// still under way when the process exits are deleted.
/// </summary>
public static class AtomicFile
{
    static readonly ConcurrentDictionary<string, byte> UnderWay = new();

    static AtomicFile() => AppDomain.CurrentDomain.ProcessExit += (_, _) => DeleteUnfinished();

    /// <exception cref="IOException">The folder cannot be created or the file written; the message names the path.</exception>
    public static void Write(string path, ReadOnlySpan<byte> bytes)
    {
        string full;
        try { full = Path.GetFullPath(path); }
        catch (Exception e) when (e is ArgumentException or NotSupportedException or PathTooLongException)
        {
            throw new IOException($"{path}: not a usable file name ({e.Message})");
        }
        string temporary = Path.Combine(Path.GetDirectoryName(full) ?? ".", $".{Path.GetFileName(full)}.{Environment.ProcessId}.partial");
        UnderWay[temporary] = 0;
        try
        {
            Directory.CreateDirectory(Path.GetDirectoryName(full)!);
            using (var stream = new FileStream(temporary, FileMode.Create, FileAccess.Write, FileShare.None))
                stream.Write(bytes);
            File.Move(temporary, full, overwrite: true);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            TryDelete(temporary);
            throw new IOException($"{path}: cannot write ({e.Message})");
        }
        finally
        {
            UnderWay.TryRemove(temporary, out _);
        }
    }

    public static void WriteAllText(string path, string text) => Write(path, System.Text.Encoding.UTF8.GetBytes(text));

    /// <summary>Deletes the temporary files of writes that did not finish (the process is being stopped).</summary>
    public static void DeleteUnfinished()
    {
        foreach (var temporary in UnderWay.Keys) TryDelete(temporary);
    }

    static void TryDelete(string path)
    {
        try { File.Delete(path); }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException) { } // best effort: the process is ending
    }
}
