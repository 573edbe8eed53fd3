using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.6 Min &amp; Mag filters side by side: Nearest on the left, Linear on the right. Top row:
/// magnification, a 32x32-texel part of the taxi (the "TA" on the cab) blown up about 4 times: Nearest shows square
/// texels, Linear blurs them. Bottom row, left to right Nearest, Linear and LinearMipmapLinear: minification, the
/// 64-texel checkerboard repeated 40 times across each panel (about 10 texels per pixel, so a pixel spans more
/// than one of its 8-texel squares): Nearest picks single texels and breaks the pattern into moiré, Linear averages only 2x2
/// texels and aliases as much, and only the mipmapped filter reads a smaller level and gives the even grey the
/// squares average to (the problem mipmaps solve, 1.8.10). Each filter is its own texture: changing filters at
/// run time costs more than keeping a second texture.
/// </summary>
public sealed class TextureFilters : GameFramework.Game
{
    int taxiNearest = -1, taxiLinear = -1, checkerNearest = -1, checkerLinear = -1, checkerMipmapped = -1;

    /// <summary>Checkerboard repeats across a bottom panel: 40 × 64 texels over about 260 pixels.</summary>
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

    public override void Render()
    {
        float size = Math.Min(Width * 0.42f, Height * 0.44f);
        float left = Width / 2f - size - 8, right = Width / 2f + 8, top = Height / 2f - size - 6, bottom = Height / 2f + 6;
        GL.Color3(1f, 1f, 1f);
        // The cab's "TA": texels 100..132 across, 184..216 down, of the 256x256 taxi.
        var cab = (U0: 100f / 256, V0: 184f / 256, U1: 132f / 256, V1: 216f / 256);
        Panel(taxiNearest, left, top, size, size, cab);
        Panel(taxiLinear, right, top, size, size, cab);
        // Three panels share the two top panels' width; each is as high as a top one.
        float width = (2 * size + 16 - 2 * 8) / 3;
        var tiled = (U0: 0f, V0: 0f, U1: Repeats * width / size, V1: Repeats);
        int[] filters = [checkerNearest, checkerLinear, checkerMipmapped];
        for (int i = 0; i < 3; i++)
            Panel(filters[i], left + i * (width + 8), bottom, width, size, tiled);
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    static void Panel(int texture, float left, float top, float width, float size, (float U0, float V0, float U1, float V1) uv)
    {
        GL.BindTexture(TextureTarget.Texture2D, texture);
        GL.Begin(PrimitiveType.Quads);
        GL.TexCoord2(uv.U0, uv.V1); GL.Vertex2(left, top + size);
        GL.TexCoord2(uv.U1, uv.V1); GL.Vertex2(left + width, top + size);
        GL.TexCoord2(uv.U1, uv.V0); GL.Vertex2(left + width, top);
        GL.TexCoord2(uv.U0, uv.V0); GL.Vertex2(left, top);
        GL.End();
    }

    public override void Shutdown()
    {
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.DeleteTextures(5, [taxiNearest, taxiLinear, checkerNearest, checkerLinear, checkerMipmapped]);
    }
}
