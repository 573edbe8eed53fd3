using GameHosting;
using GameHosting.Imaging;
using GameFramework.Imaging;

namespace GameApplication.WindowExtras;

/// <summary>F12: the next frame as the scene drew it, taken before the overlay is drawn over it.</summary>
/// <param name="notice">Where "saved PATH" is shown (the window's one notice line).</param>
internal sealed class Screenshot(OnScreenNotice? notice = null)
{
    readonly OnScreenNotice notice = notice ?? new();
    string? path;

    /// <summary>How many rendered frames the "saved" line stays on screen (three seconds at 60 Hz).</summary>
    public const int NoticeFrames = OnScreenNotice.Frames;

    /// <summary>"saved /full/path.png" for a while after F12, shown at the bottom of the window; null otherwise.</summary>
    public string? Notice => notice.Text;

    /// <summary>Asks for the next frame, saved in <paramref name="folder"/> (the current folder by default).</summary>
    public void Request(string sceneId, string folder = "") =>
        path = Path.Combine(folder, $"screenshot-{sceneId}-{DateTime.Now.ToString("yyyyMMdd-HHmmss", System.Globalization.CultureInfo.InvariantCulture)}.png");

    /// <summary>Saves the frame in the window's back buffer if one was requested.</summary>
    public void SaveIfRequested(int w, int h)
    {
        if (path == null) return;
        PngWriter.Write(path, FrameCapture.Read(w, h));
        notice.Show($"saved {Path.GetFullPath(path)}");
        Console.WriteLine(Notice);
        path = null;
    }

    /// <summary>One rendered frame of the notice gone.</summary>
    public void CountFrame() => notice.CountFrame();
}
