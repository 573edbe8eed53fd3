using GameFramework;
using GameFramework.Imaging;

namespace GameApplication.Overlay;

/// <summary>
/// The scene browser's previews: each scene's first golden frame, <c>Tests/Goldens/&lt;id&gt;/frame-&lt;N&gt;.png</c>, found
/// in the repository the application runs from (looked for above the application's folder, then above the current
/// folder). A scene without a golden file, or an application run outside the repository, has no preview.
/// </summary>
public static class GoldenPreviews
{
    static readonly System.Collections.Concurrent.ConcurrentDictionary<string, string?> Found = new(); // the browser asks every frame
    static readonly Lazy<string?> Folder = new(() => Find(AppContext.BaseDirectory) ?? Find(Directory.GetCurrentDirectory()));

    /// <summary>The nearest <c>Tests/Goldens</c> at or above <paramref name="start"/>, or null.</summary>
    public static string? Find(string start)
    {
        for (var dir = new DirectoryInfo(start); dir != null; dir = dir.Parent)
        {
            string goldens = Path.Combine(dir.FullName, "Tests", "Goldens");
            if (Directory.Exists(goldens)) return goldens;
        }
        return null;
    }

    /// <summary>The PNG of <paramref name="scene"/>'s first golden frame in <paramref name="goldens"/> (the repository's by default), or null when there is none.</summary>
    public static string? FirstGolden(SceneInfo scene, string? goldens = null)
    {
        if (goldens == null) return Found.GetOrAdd(scene.Id, _ => Folder.Value == null ? null : FirstGolden(scene, Folder.Value));
        if (scene.GoldenFrames.Length == 0) return null;
        string path = Path.Combine(goldens, scene.Id, $"frame-{scene.GoldenFrames[0]}.png");
        return File.Exists(path) ? path : null;
    }

    /// <summary>The PNG at <paramref name="path"/> shrunk to <paramref name="width"/> x <paramref name="height"/> (each pixel the
    /// mean of its box of the picture), or null when it cannot be read.</summary>
    public static RgbaImage? Thumbnail(string path, int width, int height)
    {
        RgbaImage image;
        try { image = Png.Read(path); }
        catch (Exception e) when (e is IOException or InvalidDataException or UnauthorizedAccessException) { return null; }
        var thumb = new RgbaImage(width, height);
        for (int ty = 0; ty < height; ty++)
            for (int tx = 0; tx < width; tx++)
            {
                int x0 = tx * image.Width / width, x1 = Math.Max(x0 + 1, (tx + 1) * image.Width / width);
                int y0 = ty * image.Height / height, y1 = Math.Max(y0 + 1, (ty + 1) * image.Height / height);
                long r = 0, g = 0, b = 0;
                for (int y = y0; y < y1; y++)
                    for (int x = x0; x < x1; x++)
                    {
                        int i = 4 * (y * image.Width + x);
                        r += image.Pixels[i]; g += image.Pixels[i + 1]; b += image.Pixels[i + 2];
                    }
                long n = (long)(x1 - x0) * (y1 - y0);
                int o = 4 * (ty * width + tx);
                thumb.Pixels[o] = (byte)(r / n); thumb.Pixels[o + 1] = (byte)(g / n); thumb.Pixels[o + 2] = (byte)(b / n); thumb.Pixels[o + 3] = 255;
            }
        return thumb;
    }
}
