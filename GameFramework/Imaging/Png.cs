using StbImageSharp;

namespace GameFramework.Imaging;

/// <summary>
/// PNG in through StbImageSharp (System.Drawing.Bitmap does not work on Linux), for the texture loaders. Writing PNGs
/// is the hosts' and the grader's (GameHosting's <c>PngWriter</c>): a scene never writes one.
/// </summary>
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

    /// <summary>Images larger than this on a side, or with more pixels than <see cref="MaxPixels"/>, are refused before decoding.</summary>
    public const int MaxSide = 65536;
    /// <summary>64 Mi pixels: 256 MiB of RGBA, the most one image may take.</summary>
    public const long MaxPixels = 1L << 26;

    /// <exception cref="InvalidDataException">Not a readable image, or larger than <see cref="MaxSide"/>/<see cref="MaxPixels"/>; the message names it.</exception>
    public static RgbaImage Decode(byte[] bytes, string nameForErrors)
    {
        ImageResult result;
        try
        {
            // The header first: a file claiming 100000x100000 pixels must not make us allocate 40 GB to find out.
            using (var header = new MemoryStream(bytes, writable: false))
            {
                var info = ImageInfo.FromStream(header) ?? throw new InvalidDataException($"{nameForErrors}: not a valid image (no PNG, JPEG, BMP, GIF, TGA or PSD header)");
                if (info.Width <= 0 || info.Height <= 0 || info.Width > MaxSide || info.Height > MaxSide || (long)info.Width * info.Height > MaxPixels)
                    throw new InvalidDataException($"{nameForErrors}: {info.Width}x{info.Height} is outside the sizes read here (sides 1..{MaxSide}, at most {MaxPixels} pixels)");
            }
            result = ImageResult.FromMemory(bytes, ColorComponents.RedGreenBlueAlpha);
        }
        catch (InvalidDataException) { throw; }
        catch (Exception e) // stb reports a corrupt file with a bare Exception (or whatever its decoder tripped over)
        {
            throw new InvalidDataException($"{nameForErrors}: not a valid image ({MessageText.OneLine(e.Message, 200)})");
        }
        if (result?.Data == null || result.Width <= 0 || result.Height <= 0 || result.Data.Length != (long)result.Width * result.Height * 4)
            throw new InvalidDataException($"{nameForErrors}: not a valid image");
        return new RgbaImage(result.Width, result.Height, result.Data);
    }
}
