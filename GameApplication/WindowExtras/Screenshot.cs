using GameHosting;
using GameHosting.Imaging;
using GameFramework.Imaging;

namespace GameApplication.WindowExtras;

/// <summary>F12: the next frame as the scene drew it, taken before the overlay is drawn over it.</summary>
internal sealed class Screenshot
{
    string? path;

    public void Request(string sceneId) =>
        path = $"screenshot-{sceneId}-{DateTime.Now.ToString("yyyyMMdd-HHmmss", System.Globalization.CultureInfo.InvariantCulture)}.png";

    /// <summary>Saves the frame in the window's back buffer if one was requested.</summary>
    public void SaveIfRequested(int w, int h)
    {
        if (path == null) return;
        PngWriter.Write(path, FrameCapture.Read(w, h));
        Console.WriteLine($"saved {path}");
        path = null;
    }
}
