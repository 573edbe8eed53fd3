using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.11 Texture Parameters: the taxi on four quads with UVs from -2 to 2, one wrap mode each (set per
/// axis with TextureWrapS and TextureWrapT). Top left Repeat: 4x4 upright tiles. Top right MirroredRepeat:
/// every other tile flipped. Bottom left ClampToEdge: the picture once in the middle, its edge texels smeared
/// outwards. Bottom right ClampToBorder: the picture once, surrounded by the border colour (orange).
/// </summary>
public sealed class WrapModes : GameFramework.Game
{
    static readonly TextureWrapMode[] Modes =
        [TextureWrapMode.Repeat, TextureWrapMode.MirroredRepeat, TextureWrapMode.ClampToEdge, TextureWrapMode.ClampToBorder];

    public static readonly float[] BorderColor = [1f, 0.5f, 0f, 1f];

    readonly int[] textures = [-1, -1, -1, -1];

    public override void Initialize()
    {
        GL.Enable(EnableCap.Texture2D);
        for (int i = 0; i < Modes.Length; i++)
        {
            // Wrapping is a texture parameter, so each mode is its own texture object.
            textures[i] = TextureLoading.LoadGLTexture("Assets/crazy_taxi.png", out _, out _, false);
            GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapS, (int)Modes[i]);
            GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapT, (int)Modes[i]);
            GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureBorderColor, BorderColor);
        }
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

    /// <summary>The panel of mode <paramref name="i"/> in pixels (left, top, size): a 2x2 layout around the centre.</summary>
    public static (float Left, float Top, float Size) Panel(int i, int width, int height)
    {
        float size = Math.Min(width, height) * 0.45f;
        float left = i % 2 == 0 ? width / 2f - size - 5 : width / 2f + 5;
        float top = i / 2 == 0 ? height / 2f - size - 5 : height / 2f + 5;
        return (left, top, size);
    }

    public override void Render()
    {
        GL.Color3(1f, 1f, 1f);
        for (int i = 0; i < Modes.Length; i++)
        {
            var (left, top, size) = Panel(i, Width, Height);
            GL.BindTexture(TextureTarget.Texture2D, textures[i]);
            GL.Begin(PrimitiveType.Quads);
            GL.TexCoord2(-2f, 2f); GL.Vertex2(left, top + size);
            GL.TexCoord2(2f, 2f); GL.Vertex2(left + size, top + size);
            GL.TexCoord2(2f, -2f); GL.Vertex2(left + size, top);
            GL.TexCoord2(-2f, -2f); GL.Vertex2(left, top);
            GL.End();
        }
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    public override void Shutdown()
    {
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.DeleteTextures(textures.Length, textures);
    }
}
