using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.6 Min &amp; Mag filters side by side, each panel labelled under it. Top row, MAG NEAREST and MAG LINEAR:
/// magnification, a 32x32-texel part of the taxi (the "TA" on the cab) blown up about 7.5 times at 800x600: Nearest shows square
/// texels, Linear blurs them. Bottom row, MIN NEAREST, MIN LINEAR and MIN LINEAR MIPMAP LINEAR: minification, the
/// 64-texel checkerboard repeated 40 times down each panel (about 10 texels per pixel, so a pixel spans more
/// than one of its 8-texel squares): Nearest picks single texels and breaks the pattern into moiré, Linear averages only 2x2
/// texels and aliases as much, and only the mipmapped filter reads a smaller level and gives the even grey the
/// squares average to (the problem mipmaps solve, 1.8.10). Each filter is its own texture: changing filters at
/// run time costs more than keeping a second texture. The labels are textured quads too, cut from one atlas
/// (Assets/filter_labels.png) with normalised UVs and magnified with Nearest, so their letters stay sharp.
/// </summary>
public sealed class TextureFilters : GameFramework.Game
{
    int taxiNearest = -1, taxiLinear = -1, checkerNearest = -1, checkerLinear = -1, checkerMipmapped = -1, labels = -1;

    /// <summary>Checkerboard repeats down a bottom panel: 40 × 64 texels over 242 pixels at 800x600.</summary>
    public const float Repeats = 40;

    public override void Initialize()
    {
        GL.Enable(EnableCap.Texture2D);
        taxiNearest = TextureLoading.LoadGLTexture("Assets/crazy_taxi.png", out _, out _, true);
        taxiLinear = TextureLoading.LoadGLTexture("Assets/crazy_taxi.png", out _, out _, false);
        checkerNearest = TextureLoading.LoadGLTexture("Assets/checker.png", out _, out _, true);
        checkerLinear = TextureLoading.LoadGLTexture("Assets/checker.png", out _, out _, false);
        checkerMipmapped = TextureLoading.LoadGLTexture("Assets/checker.png", out _, out _, false);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.LinearMipmapLinear);
        GL.GenerateMipmap(GenerateMipmapTarget.Texture2D); // the levels the mipmapped filter reads from
        labels = TextureLoading.LoadGLTexture("Assets/filter_labels.png", out _, out _, true);
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        GL.Ortho(0, width, height, 0, -1, 1);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    /// <summary>The layout's scale: 1 in the book's 800x600 window, where a label texel is 2x2 pixels.</summary>
    static float Scale(int width, int height) => Math.Min(width / 800f, height / 600f);

    /// <summary>
    /// Panel <paramref name="i"/> in pixels: 0 and 1 the magnified taxi (Nearest, Linear), square, side by side; 2, 3
    /// and 4 the minified checkerboard (Nearest, Linear, LinearMipmapLinear) below them, sharing the top row's width.
    /// Each row is a panel, 4 pixels, then its labels (at 800x600 the rows are 242 + 4 + 42 pixels high, 8 apart).
    /// </summary>
    public static (float Left, float Top, float Width, float Height) Panel(int i, int width, int height)
    {
        float k = Scale(width, height), size = 242 * k, row = size + 4 * k + 42 * k;
        float left = width / 2f - size - 8 * k;
        if (i < 2) return (i == 0 ? left : width / 2f + 8 * k, height / 2f - row - 4 * k, size, size);
        float third = (2 * size + 16 * k - 2 * 8 * k) / 3;
        return (left + (i - 2) * (third + 8 * k), height / 2f + 4 * k, third, size);
    }

    /// <summary>The label of panel <paramref name="i"/> in pixels: 158x42 at 800x600 (a 79x21-texel cell of the atlas,
    /// 2 pixels a texel), centred 4 pixels under the panel, on whole pixels so Nearest gives every texel the same size.</summary>
    public static (float Left, float Top, float Width, float Height) Label(int i, int width, int height)
    {
        float k = Scale(width, height);
        var panel = Panel(i, width, height);
        return (MathF.Round(panel.Left + (panel.Width - 158 * k) / 2), MathF.Round(panel.Top + panel.Height + 4 * k), 158 * k, 42 * k);
    }

    public override void Render()
    {
        GL.Color3(1f, 1f, 1f);
        // The cab's "TA": texels 100..132 across, 184..216 down, of the 256x256 taxi.
        var cab = (U0: 100f / 256, V0: 184f / 256, U1: 132f / 256, V1: 216f / 256);
        Quad(taxiNearest, Panel(0, Width, Height), cab);
        Quad(taxiLinear, Panel(1, Width, Height), cab);
        // The checkerboard tiles (Repeat, GL's default wrap) 40 times down each bottom panel, squares kept square.
        var bottom = Panel(2, Width, Height);
        var tiled = (U0: 0f, V0: 0f, U1: Repeats * bottom.Width / bottom.Height, V1: Repeats);
        Quad(checkerNearest, bottom, tiled);
        Quad(checkerLinear, Panel(3, Width, Height), tiled);
        Quad(checkerMipmapped, Panel(4, Width, Height), tiled);
        // Each label is its cell of the 128x128 atlas: 79x21 texels, the cells one under the other every 24 texels.
        for (int i = 0; i < 5; i++)
            Quad(labels, Label(i, Width, Height), (0f, 24f * i / 128, 79f / 128, (24f * i + 21) / 128));
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    /// <summary>The book's quad with its reversed V: (U0, V0) at the top-left corner.</summary>
    static void Quad(int texture, (float Left, float Top, float Width, float Height) at, (float U0, float V0, float U1, float V1) uv)
    {
        GL.BindTexture(TextureTarget.Texture2D, texture);
        GL.Begin(PrimitiveType.Quads);
        GL.TexCoord2(uv.U0, uv.V1); GL.Vertex2(at.Left, at.Top + at.Height);
        GL.TexCoord2(uv.U1, uv.V1); GL.Vertex2(at.Left + at.Width, at.Top + at.Height);
        GL.TexCoord2(uv.U1, uv.V0); GL.Vertex2(at.Left + at.Width, at.Top);
        GL.TexCoord2(uv.U0, uv.V0); GL.Vertex2(at.Left, at.Top);
        GL.End();
    }

    public override void Shutdown()
    {
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.DeleteTextures(6, [taxiNearest, taxiLinear, checkerNearest, checkerLinear, checkerMipmapped, labels]);
    }
}
