using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.11 Texture Parameters, On your own, on the mipmapped scene of 1.8.10: the taxi quad's UVs run from -2 to 2 with Repeat on S and T, so the
/// picture tiles 4x4; the houses are unchanged.
/// </summary>
public class TexturedPlanesRepeat : TexturedPlanesMipmapped
{
    public override void Initialize()
    {
        base.Initialize();
        // GL's default is already Repeat, but the exercise is about saying so.
        GL.BindTexture(TextureTarget.Texture2D, taxiTexture);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapS, (int)TextureWrapMode.Repeat);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapT, (int)TextureWrapMode.Repeat);
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    protected override void RenderTaxiPlane()
    {
        GL.BindTexture(TextureTarget.Texture2D, taxiTexture);
        TaxiQuad(-2f, 2f);
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }
}
