using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.10 Mip Mapping, the follow-along on TexturedPlanes: every texture of the S6 scene gets the
/// LinearMipmapLinear min filter (mag stays Linear: magnification has no mipmaps) and its mip chain from
/// <c>GL.GenerateMipmap</c>, called after the upload.
/// </summary>
public class TexturedPlanesMipmapped : TexturedPlanesBlended
{
    protected override int LoadTexture(string filename)
    {
        int id = base.LoadTexture(filename); // generated, bound, filtered and uploaded
        GL.BindTexture(TextureTarget.Texture2D, id);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.LinearMipmapLinear);
        GL.GenerateMipmap(GenerateMipmapTarget.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        return id;
    }
}
