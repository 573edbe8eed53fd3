using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;

namespace GameFramework.Hosting;

/// <summary>Reads the current frame back from GL, top row first.</summary>
public static class FrameCapture
{
    public static RgbaImage Read(int width, int height)
    {
        GL.Finish();
        GL.PixelStore(PixelStoreParameter.PackAlignment, 1);
        var bottomUp = new byte[width * height * 4];
        GL.ReadPixels(0, 0, width, height, PixelFormat.Rgba, PixelType.UnsignedByte, bottomUp);
        return RgbaImage.FromBottomUp(width, height, bottomUp);
    }
}
