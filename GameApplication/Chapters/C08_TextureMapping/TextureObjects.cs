using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.3–1.8.7 Texture objects, binding, specifying and deleting ("So far"): two textures loaded in
/// Initialize (the taxi with Nearest, the checkerboard with Linear), deleted in Shutdown. Render draws four
/// quads in pixel coordinates: the taxi; the checkerboard; the taxi again with <c>GL.Color3(0,0,1)</c> (the
/// texture is multiplied by the colour: only its blue channel is left); and a quad drawn after binding 0,
/// which has no texture and shows its vertex colour.
/// </summary>
public sealed class TextureObjects : GameFramework.Game
{
    int texture1 = -1;
    int texture2 = -1;
    int width, height;

    public override void Initialize()
    {
        GL.Enable(EnableCap.Texture2D);
        texture1 = TextureLoading.LoadGLTexture("Assets/crazy_taxi.png", out width, out height, true);
        texture2 = TextureLoading.LoadGLTexture("Assets/checker.png", out width, out height, false);
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        // One unit per pixel, (0,0) at the top-left.
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        GL.Ortho(0, width, height, 0, -1, 1);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Render()
    {
        float size = Math.Min(Width / 4.5f, Height * 0.6f), gap = (Width - 4 * size) / 5, top = (Height - size) / 2;

        GL.Color3(1f, 1f, 1f);
        GL.BindTexture(TextureTarget.Texture2D, texture1);
        Quad(gap, top, size);
        GL.BindTexture(TextureTarget.Texture2D, texture2);
        Quad(2 * gap + size, top, size);
        GL.Color3(0f, 0f, 1f); // modulated: the taxi keeps only its blue channel
        GL.BindTexture(TextureTarget.Texture2D, texture1);
        Quad(3 * gap + 2 * size, top, size);
        GL.Color3(1f, 0.6f, 0.1f); // nothing bound: texturing has no texture, the vertex colour shows
        GL.BindTexture(TextureTarget.Texture2D, 0);
        Quad(4 * gap + 3 * size, top, size);
    }

    /// <summary>The book's quad with its reversed V: TexCoord2(0,0) at the top-left corner.</summary>
    static void Quad(float left, float top, float size)
    {
        float right = left + size, bottom = top + size;
        GL.Begin(PrimitiveType.Quads);
        GL.TexCoord2(0f, 1f); GL.Vertex2(left, bottom);
        GL.TexCoord2(1f, 1f); GL.Vertex2(right, bottom);
        GL.TexCoord2(1f, 0f); GL.Vertex2(right, top);
        GL.TexCoord2(0f, 0f); GL.Vertex2(left, top);
        GL.End();
    }

    public override void Shutdown()
    {
        GL.BindTexture(TextureTarget.Texture2D, 0); // unbind before deleting
        GL.DeleteTexture(texture1);
        GL.DeleteTexture(texture2);
        texture1 = texture2 = -1;
    }
}
