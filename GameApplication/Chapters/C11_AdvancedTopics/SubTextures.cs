using GameFramework;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.2 Sub Textures, done with the calls GL has for it (the book's description is vague and partly wrong:
/// see the errata). Three panels of the taxi picture, Nearest filtered so every texel is visible:
/// <list type="number">
/// <item>left, the whole picture as one texture, the cab's rectangle outlined: an atlas read by UVs (1.8);</item>
/// <item>middle, the cab as its own 128x128 texture, cut out of the picture in memory at upload time with
/// <c>PixelStore(UnpackRowLength, 256)</c>, <c>UnpackSkipPixels</c> and <c>UnpackSkipRows</c>: GL reads one
/// rectangle of the bigger image, no copy needed;</item>
/// <item>right, a copy of the picture whose top-right 64x64 corner (the fare panel) is repainted every frame
/// with <c>GL.TexSubImage2D</c>, which overwrites a region of an existing texture in place; a radar sweep
/// turns there, the rest of the texture is never touched again.</item>
/// </list>
/// </summary>
public sealed class SubTextures : Game
{
    /// <summary>The cab's rectangle in the taxi picture (texels from the top-left) and the live region's.</summary>
    public static readonly (int X, int Y, int W, int H) Cab = (64, 128, 128, 128), Live = (192, 0, 64, 64);

    RgbaImage taxi = null!;
    int whole, cab, live;
    readonly byte[] region = new byte[Live.W * Live.H * 4];
    float seconds;

    /// <summary>Panel <paramref name="i"/> (0 whole, 1 cab, 2 live) in pixels from the top-left: left, top, side.</summary>
    public static (float Left, float Top, float Size) Panel(int i, int width, int height)
    {
        float size = MathF.Min(width * 0.3f, height * 0.8f), gap = (width - 3 * size) / 4;
        return (gap + i * (size + gap), (height - size) / 2, size);
    }

    static int NewTexture()
    {
        int id = GL.GenTexture();
        GL.BindTexture(TextureTarget.Texture2D, id);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.Nearest);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMagFilter, (int)TextureMagFilter.Nearest);
        return id;
    }

    public override void Initialize()
    {
        taxi = Png.Read(TextureManager.ResolvePath("Assets/crazy_taxi.png")); // RGBA, top row first

        whole = NewTexture();
        GL.TexImage2D(TextureTarget.Texture2D, 0, PixelInternalFormat.Rgba, taxi.Width, taxi.Height, 0,
            PixelFormat.Rgba, PixelType.UnsignedByte, taxi.Pixels);

        // The cab alone: GL walks rows of 256 pixels, skips Cab.X pixels into each and Cab.Y rows, and reads
        // a 128x128 rectangle from the same array.
        cab = NewTexture();
        GL.PixelStore(PixelStoreParameter.UnpackRowLength, taxi.Width);
        GL.PixelStore(PixelStoreParameter.UnpackSkipPixels, Cab.X);
        GL.PixelStore(PixelStoreParameter.UnpackSkipRows, Cab.Y);
        GL.TexImage2D(TextureTarget.Texture2D, 0, PixelInternalFormat.Rgba, Cab.W, Cab.H, 0,
            PixelFormat.Rgba, PixelType.UnsignedByte, taxi.Pixels);
        // Pixel-store state applies to every later upload: put it back.
        GL.PixelStore(PixelStoreParameter.UnpackRowLength, 0);
        GL.PixelStore(PixelStoreParameter.UnpackSkipPixels, 0);
        GL.PixelStore(PixelStoreParameter.UnpackSkipRows, 0);

        live = NewTexture();
        GL.TexImage2D(TextureTarget.Texture2D, 0, PixelInternalFormat.Rgba, taxi.Width, taxi.Height, 0,
            PixelFormat.Rgba, PixelType.UnsignedByte, taxi.Pixels);
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        GL.Ortho(0, width, height, 0, -1, 1);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
    }

    public override void Update(float dTime) => seconds += dTime;

    /// <summary>Paints the radar into <see cref="region"/>: a dark green disc, rings, and a bright hand at 90 degrees a second with a fading trail.</summary>
    void PaintRadar()
    {
        float hand = seconds * MathF.PI / 2f;
        for (int y = 0; y < Live.H; y++)
            for (int x = 0; x < Live.W; x++)
            {
                float dx = x + 0.5f - Live.W / 2f, dy = Live.H / 2f - (y + 0.5f), r = MathF.Sqrt(dx * dx + dy * dy);
                float behind = ((hand - MathF.Atan2(dy, dx)) % (2 * MathF.PI) + 2 * MathF.PI) % (2 * MathF.PI);
                float trail = MathF.Max(0f, 1f - behind / 1.5f);
                bool ring = MathF.Abs(r - 12f) < 0.7f || MathF.Abs(r - 24f) < 0.7f;
                int i = (y * Live.W + x) * 4;
                byte g = (byte)(r > 30f ? 20 : Math.Min(255, 40 + (int)(215 * trail) + (ring ? 60 : 0)));
                region[i] = 10;
                region[i + 1] = g;
                region[i + 2] = (byte)(r > 30f ? 30 : 20);
                region[i + 3] = 255;
            }
    }

    public override void Render()
    {
        // The live texture's corner, overwritten in place (same size and format as the texture's own texels).
        PaintRadar();
        GL.BindTexture(TextureTarget.Texture2D, live);
        GL.TexSubImage2D(TextureTarget.Texture2D, 0, Live.X, Live.Y, Live.W, Live.H, PixelFormat.Rgba, PixelType.UnsignedByte, region);

        GL.Enable(EnableCap.Texture2D);
        GL.Color3(1f, 1f, 1f);
        int[] textures = [whole, cab, live];
        for (int i = 0; i < 3; i++)
        {
            var (left, top, size) = Panel(i, Width, Height);
            GL.BindTexture(TextureTarget.Texture2D, textures[i]);
            GL.Begin(PrimitiveType.Quads);
            GL.TexCoord2(0f, 0f); GL.Vertex2(left, top);
            GL.TexCoord2(0f, 1f); GL.Vertex2(left, top + size);
            GL.TexCoord2(1f, 1f); GL.Vertex2(left + size, top + size);
            GL.TexCoord2(1f, 0f); GL.Vertex2(left + size, top);
            GL.End();
        }
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.Disable(EnableCap.Texture2D);

        // On the whole picture, outline the cab (red) and the live region (green): what the other two panels show.
        var (l, t, s) = Panel(0, Width, Height);
        foreach (var (rect, r, g) in new[] { (Cab, 1f, 0f), (Live, 0f, 1f) })
        {
            float k = s / taxi.Width;
            GL.Color3(r, g, 0f);
            GL.Begin(PrimitiveType.LineLoop);
            GL.Vertex2(l + rect.X * k + 0.5f, t + rect.Y * k + 0.5f);
            GL.Vertex2(l + rect.X * k + 0.5f, t + (rect.Y + rect.H) * k - 0.5f);
            GL.Vertex2(l + (rect.X + rect.W) * k - 0.5f, t + (rect.Y + rect.H) * k - 0.5f);
            GL.Vertex2(l + (rect.X + rect.W) * k - 0.5f, t + rect.Y * k + 0.5f);
            GL.End();
        }
        GL.Color3(1f, 1f, 1f);
    }

    public override void Shutdown()
    {
        GL.DeleteTextures(3, new[] { whole, cab, live });
    }
}
