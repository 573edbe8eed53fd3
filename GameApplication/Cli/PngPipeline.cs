using GameFramework.Imaging;

namespace GameApplication.Cli;

/// <summary>
/// Writes PNG files on the thread pool while the caller goes on rendering, and reports each written file in the
/// order the files were given. Encoding an 800×600 frame costs more than rendering most scenes, and it needs no
/// GL, so it can overlap the (single-threaded, one-context) rendering; the bytes written are the same.
/// At most <c>maxPending</c> frames wait in memory.
/// </summary>
public sealed class PngPipeline(Action<string> written, int maxPending)
{
    readonly Queue<(string Path, Task Write)> pending = new();

    /// <exception cref="IOException">A file given earlier could not be written (as from <see cref="Png.Write"/>).</exception>
    public void Add(string path, RgbaImage image)
    {
        pending.Enqueue((path, Task.Run(() => Png.Write(path, image))));
        while (pending.Count > maxPending || (pending.Count > 0 && pending.Peek().Write.IsCompleted)) FinishOldest();
    }

    /// <summary>Waits for every file; reports them in order.</summary>
    public void Drain()
    {
        while (pending.Count > 0) FinishOldest();
    }

    void FinishOldest()
    {
        var (path, write) = pending.Dequeue();
        write.GetAwaiter().GetResult(); // rethrows Png.Write's own exception, as the serial loop did
        written(path);
    }
}
