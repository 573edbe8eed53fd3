using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace Tests.Chapter11;

/// <summary>
/// What the 1.11 surface checks share: a frame with its depth buffer (to find the world point under a pixel
/// with our own inverse matrices) and bilinear sampling of an asset as GL's Linear filter does it.
/// </summary>
public static class SurfacesProbe
{
    public sealed record Frame(RgbaImage Color, float[] Depth, int Width, int Height)
    {
        /// <summary>Window depth (0 near .. 1 far) under pixel (x, y), rows top first like the image.</summary>
        public float DepthAt(int x, int y) => Depth[(Height - 1 - y) * Width + x];

        /// <summary>The world point drawn at pixel (x, y), unprojected with Inverse(projection · view).</summary>
        public Vector3 WorldAt(int x, int y, Matrix4 projection, Matrix4 view)
        {
            var ndc = new Vector4((x + 0.5f) / Width * 2 - 1, 1 - (y + 0.5f) / Height * 2, DepthAt(x, y) * 2 - 1, 1);
            var p = Matrix4.Inverse(projection * view) * ndc;
            return new Vector3(p.X / p.W, p.Y / p.W, p.Z / p.W);
        }
    }

    /// <summary>Renders frame <paramref name="frame"/> (that many updates of 1/60 s) and reads colour and depth.</summary>
    public static Frame Render(Func<Game> create, int frame, int width = 400, int height = 300)
    {
        using var context = new OffscreenContext(width, height);
        var driver = new SceneDriver(create());
        driver.Start(width, height);
        try
        {
            for (int i = 1; i <= frame; i++) driver.Update(SceneDriver.FixedTimestep, new InputFrame());
            driver.Render();
            GLCheck.ThrowIfError("rendering");
            var color = context.ReadPixels();
            var depth = new float[width * height];
            GL.ReadPixels(0, 0, width, height, PixelFormat.DepthComponent, PixelType.Float, depth);
            GLCheck.ThrowIfError("reading depth");
            return new Frame(color, depth, width, height);
        }
        finally
        {
            driver.Stop();
        }
    }

    public static RgbaImage Asset(string name) => Png.Read(TextureManager.ResolvePath("Assets/" + name));

    /// <summary>
    /// Channel <paramref name="channel"/> (0 R .. 3 A) of <paramref name="image"/> at texture coordinate (s, t) in
    /// 0..1, filtered like GL_LINEAR with clamp-to-edge (texel centres at (k + 0.5) / size), in 0..1.
    /// </summary>
    public static float Bilinear(RgbaImage image, float s, float t, int channel)
    {
        float x = s * image.Width - 0.5f, y = t * image.Height - 0.5f;
        int x0 = (int)MathF.Floor(x), y0 = (int)MathF.Floor(y);
        float fx = x - x0, fy = y - y0;
        float Texel(int tx, int ty)
        {
            tx = Math.Clamp(tx, 0, image.Width - 1);
            ty = Math.Clamp(ty, 0, image.Height - 1);
            return image.Pixels[(ty * image.Width + tx) * 4 + channel] / 255f;
        }
        float top = Texel(x0, y0) + (Texel(x0 + 1, y0) - Texel(x0, y0)) * fx;
        float bottom = Texel(x0, y0 + 1) + (Texel(x0 + 1, y0 + 1) - Texel(x0, y0 + 1)) * fx;
        return top + (bottom - top) * fy;
    }

    /// <summary>The largest channel difference of two pixels (RGB).</summary>
    public static int Delta((byte R, byte G, byte B, byte A) a, (byte R, byte G, byte B, byte A) b) =>
        Math.Max(Math.Abs(a.R - b.R), Math.Max(Math.Abs(a.G - b.G), Math.Abs(a.B - b.B)));
}
