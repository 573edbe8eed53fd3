namespace GameFramework.Imaging;

/// <summary>An 8-bit RGBA picture, rows top first (as on screen, not as GL stores them).</summary>
public sealed class RgbaImage
{
    public int Width { get; }
    public int Height { get; }
    public byte[] Pixels { get; }

    public RgbaImage(int width, int height, byte[]? pixels = null)
    {
        if (width <= 0 || height <= 0) throw new ArgumentOutOfRangeException(nameof(width), $"image size {width}x{height} must be positive");
        pixels ??= new byte[width * height * 4];
        if (pixels.Length != width * height * 4) throw new ArgumentException($"expected {width * height * 4} bytes, got {pixels.Length}", nameof(pixels));
        Width = width;
        Height = height;
        Pixels = pixels;
    }

    public (byte R, byte G, byte B, byte A) this[int x, int y]
    {
        get
        {
            int i = (y * Width + x) * 4;
            return (Pixels[i], Pixels[i + 1], Pixels[i + 2], Pixels[i + 3]);
        }
        set
        {
            int i = (y * Width + x) * 4;
            (Pixels[i], Pixels[i + 1], Pixels[i + 2], Pixels[i + 3]) = value;
        }
    }

    /// <summary>Builds an image from rows stored bottom first, as <c>glReadPixels</c> returns them.</summary>
    public static RgbaImage FromBottomUp(int width, int height, ReadOnlySpan<byte> bottomUp)
    {
        var image = new RgbaImage(width, height);
        int stride = width * 4;
        for (int y = 0; y < height; y++)
            bottomUp.Slice((height - 1 - y) * stride, stride).CopyTo(image.Pixels.AsSpan(y * stride, stride));
        return image;
    }

    public bool SameAs(RgbaImage other) =>
        Width == other.Width && Height == other.Height && Pixels.AsSpan().SequenceEqual(other.Pixels);
}
