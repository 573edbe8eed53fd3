using GameFramework.Imaging;
using StbImageWriteSharp;

namespace GameHosting.Imaging;

/// <summary>
/// PNG out, through StbImageWriteSharp: goldens, screenshots, report frames and generated assets. Reading PNGs is
/// <see cref="Png"/>'s, in GameFramework, where the texture loaders need it.
/// </summary>
public static class PngWriter
{
    public static byte[] Encode(RgbaImage image)
    {
        using var stream = new MemoryStream();
        new ImageWriter().WritePng(image.Pixels, image.Width, image.Height, ColorComponents.RedGreenBlueAlpha, stream);
        return stream.ToArray();
    }

    /// <summary>Writes <paramref name="image"/> as PNG, creating the folder; under a temporary name first, so an
    /// interrupted write never leaves a truncated PNG under the real name.</summary>
    /// <exception cref="IOException">The path cannot be written; the message names it.</exception>
    public static void Write(string path, RgbaImage image)
    {
        AtomicFile.Write(path, Encode(image));
    }
}
