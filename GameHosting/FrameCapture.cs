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
        var bottomUp = new byte[width * height * 4];
        GL.ReadPixels(0, 0, width, height, PixelFormat.Rgba, PixelType.UnsignedByte, bottomUp);
        GL.BindBuffer(BufferTarget.PixelPackBuffer, packBuffer);
        GL.PopClientAttrib();
        if (!keepAlpha)
            for (int i = 3; i < bottomUp.Length; i += 4) bottomUp[i] = 255;
        return RgbaImage.FromBottomUp(width, height, bottomUp);
    }
}
