using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.9 step S3 (On your own #1): load crazy_taxi.png in Initialize (Linear filters), bind it before
/// <c>GL.Begin</c>, give each vertex of the quad a UV so the picture is upright and unmirrored, unbind after,
/// and delete the texture in Shutdown.
/// </summary>
public class TexturedPlanesTaxi : TexturedPlanesWhiteQuad
{
    protected int taxiTexture = -1;

    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Texture2D);
        taxiTexture = LoadTexture("Assets/crazy_taxi.png");
    }

    /// <summary>The chapter's <see cref="TextureLoading.LoadGLTexture"/> with Linear filters; 1.8.10 adds mipmaps here.</summary>
    protected virtual int LoadTexture(string filename) => TextureLoading.LoadGLTexture(filename, out _, out _, false);

    protected override void RenderTaxiPlane()
    {
        GL.BindTexture(TextureTarget.Texture2D, taxiTexture);
        TaxiQuad(0f, 1f);
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    /// <summary>The quad with UVs from <paramref name="uvMin"/> at its top-left to <paramref name="uvMax"/> at its
    /// bottom-right: v = 0 is the picture's top row (1.8.8), and from this camera z = -2 is screen-left.</summary>
    protected static void TaxiQuad(float uvMin, float uvMax)
    {
        GL.Color3(1f, 1f, 1f);
        GL.Begin(PrimitiveType.Triangles);
        GL.TexCoord2(uvMax, uvMin); GL.Vertex3(1f, 4f, 2f);   // Top Right
        GL.TexCoord2(uvMin, uvMin); GL.Vertex3(1f, 4f, -2f);  // Top Left
        GL.TexCoord2(uvMin, uvMax); GL.Vertex3(1f, 0f, -2f);  // Bottom Left
        GL.TexCoord2(uvMax, uvMin); GL.Vertex3(1f, 4f, 2f);   // Top Right
        GL.TexCoord2(uvMin, uvMax); GL.Vertex3(1f, 0f, -2f);  // Bottom Left
        GL.TexCoord2(uvMax, uvMax); GL.Vertex3(1f, 0f, 2f);   // Bottom Right
        GL.End();
    }

    public override void Shutdown()
    {
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.DeleteTexture(taxiTexture);
        taxiTexture = -1;
        base.Shutdown();
    }
}
