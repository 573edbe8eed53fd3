using System.Numerics;
using System.Runtime.InteropServices;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;

namespace GameHosting;

/// <summary>Reads the current frame back from GL, top row first.</summary>
public static class FrameCapture
{
    /// <summary>
    /// The frame as a screen shows it: opaque, since a window ignores the alpha left in the frame buffer
    /// (a PNG that kept it would show the book's black surroundings as see-through). Tests of destination
    /// alpha ask for it with <paramref name="keepAlpha"/>.
    /// </summary>
    public static RgbaImage Read(int width, int height, bool keepAlpha = false)
    {
        var image = new RgbaImage(width, height);
        ReadInto(image, keepAlpha);
        return image;
    }

    /// <summary>
    /// <see cref="Read"/> into an image of the frame's size that the caller keeps from frame to frame: GL writes
    /// straight into its pixels (bottom row first, as GL stores them) and the rows are then swapped in place, so
    /// a frame costs no allocation.
    /// </summary>
    public static unsafe void ReadInto(RgbaImage image, bool keepAlpha = false)
    {
        int width = image.Width, height = image.Height;
        GL.Finish();
        // The pack state is the scene's to set (a student's may leave rows of another length, skipped rows or a pack
        // buffer bound, and ReadPixels would write elsewhere or nowhere): ours for the read, the scene's again after.
        GL.PushClientAttrib(ClientAttribMask.ClientPixelStoreBit);
        GL.GetInteger(GetPName.PixelPackBufferBinding, out int packBuffer);
        GL.BindBuffer(BufferTarget.PixelPackBuffer, 0);
        GL.PixelStore(PixelStoreParameter.PackAlignment, 1);
        GL.PixelStore(PixelStoreParameter.PackRowLength, 0);
        GL.PixelStore(PixelStoreParameter.PackSkipRows, 0);
        GL.PixelStore(PixelStoreParameter.PackSkipPixels, 0);
        GL.PixelStore(PixelStoreParameter.PackSwapBytes, 0);
        fixed (byte* pixels = image.Pixels)
            GL.ReadPixels(0, 0, width, height, PixelFormat.Rgba, PixelType.UnsignedByte, (IntPtr)pixels);
        GL.BindBuffer(BufferTarget.PixelPackBuffer, packBuffer);
        GL.PopClientAttrib();
        int stride = width * 4;
        Span<byte> spare = stride <= 16384 ? stackalloc byte[stride] : new byte[stride];
        for (int top = 0, bottom = height - 1; top < bottom; top++, bottom--)
        {
            var upper = image.Pixels.AsSpan(top * stride, stride);
            var lower = image.Pixels.AsSpan(bottom * stride, stride);
            upper.CopyTo(spare);
            lower.CopyTo(upper);
            spare.CopyTo(lower);
        }
        if (!keepAlpha) MakeOpaque(image.Pixels);
    }

    static void MakeOpaque(byte[] rgba)
    {
        var pixels = MemoryMarshal.Cast<byte, uint>(rgba.AsSpan());
        uint alpha = BitConverter.IsLittleEndian ? 0xFF000000u : 0x000000FFu;
        int i = 0;
        if (Vector.IsHardwareAccelerated)
        {
            var vectors = MemoryMarshal.Cast<uint, Vector<uint>>(pixels);
            var mask = new Vector<uint>(alpha);
            for (int v = 0; v < vectors.Length; v++) vectors[v] |= mask;
            i = vectors.Length * Vector<uint>.Count;
        }
        for (; i < pixels.Length; i++) pixels[i] |= alpha;
    }
}
