using StbImageSharp;
using StbImageWriteSharp;

namespace GameFramework.Imaging;

/// <summary>PNG in and out through StbImageSharp/StbImageWriteSharp (System.Drawing.Bitmap does not work on Linux).</summary>
public static class Png
{
    /// <summary>Reads a PNG (or any format stb reads) as RGBA, rows top first.</summary>
    /// <exception cref="FileNotFoundException">The file does not exist.</exception>
    /// <exception cref="IOException">The file cannot be read.</exception>
    /// <exception cref="InvalidDataException">The file is not a readable image; the message names it.</exception>
    public static RgbaImage Read(string path)
    {
        byte[] bytes;
        try { bytes = File.ReadAllBytes(path); }
        catch (Exception e) when (e is FileNotFoundException or DirectoryNotFoundException)
        {
            throw new FileNotFoundException($"{path}: no such image file", path);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new IOException($"{path}: cannot read image ({e.Message})");
        }
        return Decode(bytes, path);
    }

    public static RgbaImage Decode(byte[] bytes, string nameForErrors)
    {
        ImageResult result;
        try { result = ImageResult.FromMemory(bytes, StbImageSharp.ColorComponents.RedGreenBlueAlpha); }
        catch (Exception e) // stb reports a corrupt file with a bare Exception
        {
            throw new InvalidDataException($"{nameForErrors}: not a valid image ({e.Message})");
        }
        if (result?.Data == null || result.Width <= 0 || result.Height <= 0)
            throw new InvalidDataException($"{nameForErrors}: not a valid image");
        return new RgbaImage(result.Width, result.Height, result.Data);
    }

    public static byte[] Encode(RgbaImage image)
    {
        using var stream = new MemoryStream();
        new ImageWriter().WritePng(image.Pixels, image.Width, image.Height, StbImageWriteSharp.ColorComponents.RedGreenBlueAlpha, stream);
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
