using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;

namespace GameFramework;

/// <summary>
/// The book's <c>LoadGLTexture</c> helper (1.8.5, v2 of 1.8.6) for the scenes that teach the raw texture API:
/// generate a handle, bind it, set the filters, decode the file into CPU memory and upload it with
/// <c>GL.TexImage2D</c>. The book decodes with System.Drawing's Bitmap (Windows only); this decodes with
/// <see cref="Png"/> to RGBA, top row first, so the upload format is <c>Rgba</c> and <c>TexCoord2(0,0)</c>
/// stays the image's top-left. Scenes that just need textures use <c>TextureManager</c>.
/// </summary>
public static class TextureLoading
{
    /// <exception cref="InvalidDataException">The file is missing or not an image; the message names it.</exception>
    public static int LoadGLTexture(string filename, out int width, out int height, bool nearest)
    {
        if (string.IsNullOrEmpty(filename)) throw new ArgumentException("Load texture file path was null", nameof(filename));
        // Decode first, so a bad file leaves no texture behind.
        RgbaImage image = Png.Read(TextureManager.ResolvePath(filename));

        int id = GL.GenTexture(); // Generate a handle on the GPU
        GL.BindTexture(TextureTarget.Texture2D, id);
        // Set appropriate filters (before the upload)
        var filter = nearest ? (int)TextureMinFilter.Nearest : (int)TextureMinFilter.Linear;
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, filter);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMagFilter, filter);
        GL.TexImage2D(TextureTarget.Texture2D, 0, PixelInternalFormat.Rgba, image.Width, image.Height, 0,
            PixelFormat.Rgba, PixelType.UnsignedByte, image.Pixels);
        // The book reads bmp.Width after bmp.Dispose(); the size is taken from the decoded image instead.
        width = image.Width;
        height = image.Height;
        return id;
    }

    /// <summary>The book's <c>GetWidth</c>: asks GL for the size of a texture's base level.</summary>
    public static int GetWidth(int textureId)
    {
        GL.BindTexture(TextureTarget.Texture2D, textureId);
        GL.GetTexLevelParameter(TextureTarget.Texture2D, 0, GetTextureParameter.TextureWidth, out int result);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        return result;
    }
}
