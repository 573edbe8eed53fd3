using System.Globalization;
using System.Reflection.Metadata;
using System.Security.Cryptography;
using System.Text;

[assembly: MetadataUpdateHandler(typeof(GameApplication.WindowExtras.HotReloadHandler))]

namespace GameApplication.WindowExtras;

/// <summary>
/// What the runtime calls after <c>dotnet watch</c> applied an edit to the running program (the methods are found
/// by name: <c>ClearCache</c>, then <c>UpdateApplication</c>, with the changed types or null). It runs on the hot
/// reload agent's thread, not the window's, where GL is current: it only counts the edit, and the window's next
/// tick (<see cref="HotReload.Tick"/>) replays the scene.
/// </summary>
internal static class HotReloadHandler
{
    static int applied;

    /// <summary>How many edits were applied to the program so far.</summary>
    public static int Applied => Volatile.Read(ref applied);

    public static void ClearCache(Type[]? updatedTypes) { }

    public static void UpdateApplication(Type[]? updatedTypes) => Interlocked.Increment(ref applied);
}

/// <summary>
/// The window's side of hot reload. An edit <c>dotnet watch</c> applies in place re-creates the current scene at its
/// current frame by the timeline's deterministic replay (a new game, Initialize, Resize, the same steps with the same
/// input): an edited Render shows at once, an edited Initialize or Update from the replay, as if the scene had run
/// with the new code from frame 0; paused stays paused, slow motion slow. An edit the runtime cannot apply (a "rude"
/// one: a new field, a changed signature) makes <c>dotnet watch</c> restart the program with the same arguments; so
/// that the restart comes back to where the student was, the window writes its scene and frame to a file of the temp
/// folder, named after the program's folder, while <c>dotnet watch</c> runs it (<c>DOTNET_WATCH=1</c>), and a
/// restarted program (<c>DOTNET_WATCH_ITERATION</c> above 1) opens that scene at that frame, paused as it was.
/// </summary>
internal sealed class HotReload(MainGameWindow window)
{
    int seen = HotReloadHandler.Applied;
    long lastSaved = long.MinValue;
    (string? Scene, int Frame, bool Paused) saved;

    /// <summary>Under <c>dotnet watch</c>: the file the scene and frame are kept in across a restart; null otherwise.</summary>
    public string? StatePath { get; set; } = Environment.GetEnvironmentVariable("DOTNET_WATCH") == "1" ? DefaultStatePath : null;

    /// <summary>Whether this process is <c>dotnet watch</c>'s restart of an earlier one (which left its state).</summary>
    public static bool IsRestart =>
        int.TryParse(Environment.GetEnvironmentVariable("DOTNET_WATCH_ITERATION"), NumberStyles.None, CultureInfo.InvariantCulture, out int n) && n > 1;

    /// <summary>One file per copy of the program (its folder), so two checkouts watched at once keep their own.</summary>
    static string DefaultStatePath
    {
        get
        {
            var hash = SHA256.HashData(Encoding.UTF8.GetBytes(AppContext.BaseDirectory));
            return Path.Combine(Path.GetTempPath(), $"opengl1x-watch-{Convert.ToHexString(hash, 0, 8).ToLowerInvariant()}.txt");
        }
    }

    /// <summary>Before each of the window's ticks, on its thread: replays the scene after an applied edit; keeps the state for a restart.</summary>
    public void Tick()
    {
        int applied = HotReloadHandler.Applied;
        if (applied != seen && window.Loop != null)
        {
            seen = applied;
            Replay();
        }
        Save(force: false);
    }

    /// <summary>Re-creates the current scene at its current frame with the code as it is now.</summary>
    public void Replay()
    {
        var loop = window.Loop!;
        int frame = loop.Frame;
        bool paused = loop.Paused;
        // A rubric's verdict rests on the golden frames already seen; after an edit they are the old code's.
        window.Comparison?.Judgement.Forget();
        window.Timeline.JumpTo(frame);
        window.Loop!.Paused = paused;
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"hot reload: {window.Navigator.Scene.Id} replayed to frame {frame} with the edited code"));
    }

    /// <summary>
    /// Writes "scene-id frame paused|running" to <see cref="StatePath"/> when it changed: at once for another scene
    /// (or with <paramref name="force"/>), else at most once a second, which is all a restart can lose.
    /// </summary>
    public void Save(bool force)
    {
        if (StatePath == null || window.Loop == null) return;
        // Called every tick: compares the parts and builds the line only when it is written (no per-frame string).
        var current = (Scene: window.Navigator.Scene.Id, window.Loop.Frame, window.Loop.Paused);
        long now = Environment.TickCount64;
        if (current == saved || (!force && current.Scene == saved.Scene && now - lastSaved < 1000)) return;
        (saved, lastSaved) = (current, now);
        var state = string.Create(CultureInfo.InvariantCulture, $"{current.Scene} {current.Frame} {(current.Paused ? "paused" : "running")}");
        try
        {
            // Written beside and renamed over, so a restart never reads half a line.
            string temp = $"{StatePath}.{Environment.ProcessId}";
            File.WriteAllText(temp, state);
            File.Move(temp, StatePath, overwrite: true);
        }
        catch (IOException) { StatePath = null; } // a read-only temp folder: no resume, nothing else lost
        catch (UnauthorizedAccessException) { StatePath = null; }
    }

    /// <summary>
    /// After the first scene started: in a restart, goes to the scene and frame the last run left in
    /// <see cref="StatePath"/> (a scene this window cannot show, e.g. another than the exercise it compares, is skipped).
    /// </summary>
    public void ResumeIfRestarted()
    {
        if (StatePath == null || !IsRestart) return;
        Resume();
    }

    /// <summary>Goes to the scene and frame in <see cref="StatePath"/>, if it names one; false if not.</summary>
    public bool Resume()
    {
        if (StatePath == null || !File.Exists(StatePath)) return false;
        var parts = File.ReadAllText(StatePath).Split(' ', StringSplitOptions.RemoveEmptyEntries);
        if (parts.Length != 3 || !int.TryParse(parts[1], NumberStyles.None, CultureInfo.InvariantCulture, out int frame)) return false;
        var scene = SceneCatalog.All.FirstOrDefault(s => s.Id == parts[0]);
        if (scene == null || (window.Comparison != null && scene != window.Navigator.Scene)) return false;
        if (scene != window.Navigator.Scene)
        {
            window.StopScene();
            window.Navigator.MoveTo(SceneCatalog.IndexOf(scene));
            window.StartScene();
        }
        window.Timeline.JumpTo(frame);
        window.Loop!.Paused = parts[2] == "paused";
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"hot reload: restarted on {scene.Id} at frame {frame}"));
        return true;
    }
}
