using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.10 Mip Mapping, the follow-along on TexturedPlanes: S6 with every texture given the LinearMipmapLinear min
/// filter (mag stays Linear: magnification has no mipmaps) and its mip chain from <c>GL.GenerateMipmap</c>, called
/// after the upload. Each step of the section is a scene of its own written out in full, from Game, so its file reads like the book's listing for that step.
/// The camera looks from three times as far along the book's line of sight, (-21, 15, -21): from the book's
/// (-7, 5, -7) the taxi's 256 texels cover about 160 pixels and mipmaps change nothing a student can see; from here
/// every texture is minified several texels to a pixel, where Linear alone picks scattered texels (the lettering and
/// the huts' stripes break up, and would shimmer were the camera moving) and the mip chain keeps them smooth.
/// </summary>
public sealed class TexturedPlanesMipmapped : Game
{
    /// <summary>The camera (Render writes the same numbers out): the book's, three times as far from the origin.</summary>
    public static readonly Vector3 CameraPosition = new(-21.0f, 15.0f, -21.0f);
    public static Matrix4 View => Matrix4.LookAt(CameraPosition, new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f));

    Grid grid = null!;
    int taxiTexture = -1;
    int housesTexture = -1;

    public override void Initialize()
    {
        grid = new Grid(true);
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        GL.Enable(EnableCap.Texture2D);
        taxiTexture = TextureLoading.LoadGLTexture("Assets/crazy_taxi.png", out _, out _, false);
        // 1.8.10: the LinearMipmapLinear min filter (mag stays Linear: magnification has no mipmaps) and the
        // mip chain, generated after the upload.
        GL.BindTexture(TextureTarget.Texture2D, taxiTexture);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.LinearMipmapLinear);
        GL.GenerateMipmap(GenerateMipmapTarget.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        housesTexture = TextureLoading.LoadGLTexture("Assets/houses.png", out _, out _, false);
        // 1.8.10: the LinearMipmapLinear min filter (mag stays Linear: magnification has no mipmaps) and the
        // mip chain, generated after the upload.
        GL.BindTexture(TextureTarget.Texture2D, housesTexture);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.LinearMipmapLinear);
        GL.GenerateMipmap(GenerateMipmapTarget.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.Enable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        float aspect = (float)width / (float)height;
        Matrix4 perspective = Matrix4.Perspective(60.0f, aspect, 0.01f, 1000.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Render()
    {
        // Three times the book's distance: far enough that the textures are minified.
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(-21.0f, 15.0f, -21.0f), new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        // The grid writes no depth: the houses (S4) reach 1 unit below the floor and are drawn over it.
        GL.Disable(EnableCap.Texture2D);
        GL.Disable(EnableCap.DepthTest);
        grid.Render();
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Texture2D);

        GL.BindTexture(TextureTarget.Texture2D, taxiTexture);
        // v = 0 is the picture's top row (1.8.8), and from this camera z = -2 is screen-left: upright, unmirrored.
        GL.Color3(1f, 1f, 1f);
        GL.Begin(PrimitiveType.Triangles);
        GL.TexCoord2(1f, 0f); GL.Vertex3(1f, 4f, 2f);   // Top Right
        GL.TexCoord2(0f, 0f); GL.Vertex3(1f, 4f, -2f);  // Top Left
        GL.TexCoord2(0f, 1f); GL.Vertex3(1f, 0f, -2f);  // Bottom Left
        GL.TexCoord2(1f, 0f); GL.Vertex3(1f, 4f, 2f);   // Top Right
        GL.TexCoord2(0f, 1f); GL.Vertex3(1f, 0f, -2f);  // Bottom Left
        GL.TexCoord2(1f, 1f); GL.Vertex3(1f, 0f, 2f);   // Bottom Right
        GL.End();
        GL.BindTexture(TextureTarget.Texture2D, 0);

        // Both houses from one atlas: each corner gets the normalised UV of its rectangle of the 512x512 houses.png
        // (house 1 at 0,0 186x326, house 2 at 332,0 180x336), v = 0 at the picture's top.
        GL.BindTexture(TextureTarget.Texture2D, housesTexture);
        // House 1
        GL.Color3(1f, 1f, 1f);
        GL.PushMatrix();
        GL.Translate(-1f, 0.5f, -1f);
        GL.Rotate(-130f, 0f, 1f, 0f);
        GL.Scale(0.57f, 1f, 1f); // 186 / 326 keeps the art's aspect
        GL.Scale(3f, 3f, 3f);
        GL.Begin(PrimitiveType.Triangles);
        GL.TexCoord2(186f / 512f, 0f); GL.Vertex3(0.5f, 0.5f, 0f); // Top Right
        GL.TexCoord2(0f, 0f); GL.Vertex3(-0.5f, 0.5f, 0f); // Top Left
        GL.TexCoord2(0f, 326f / 512f); GL.Vertex3(-0.5f, -0.5f, 0f); // Bottom Left
        GL.TexCoord2(186f / 512f, 0f); GL.Vertex3(0.5f, 0.5f, 0f); // Top Right
        GL.TexCoord2(0f, 326f / 512f); GL.Vertex3(-0.5f, -0.5f, 0f); // Bottom Left
        GL.TexCoord2(186f / 512f, 326f / 512f); GL.Vertex3(0.5f, -0.5f, 0f); // Bottom Right
        GL.End();
        GL.PopMatrix();
        // House 2
        GL.Color3(1f, 1f, 1f);
        GL.PushMatrix();
        GL.Translate(-2f, 0.5f, -3f);
        GL.Rotate(-130f, 0f, 1f, 0f);
        GL.Scale(0.53f, 1f, 1f); // 180 / 336 keeps the art's aspect
        GL.Scale(3f, 3f, 3f);
        GL.Begin(PrimitiveType.Triangles);
        GL.TexCoord2(1f, 0f); GL.Vertex3(0.5f, 0.5f, 0f); // Top Right
        GL.TexCoord2(332f / 512f, 0f); GL.Vertex3(-0.5f, 0.5f, 0f); // Top Left
        GL.TexCoord2(332f / 512f, 336f / 512f); GL.Vertex3(-0.5f, -0.5f, 0f); // Bottom Left
        GL.TexCoord2(1f, 0f); GL.Vertex3(0.5f, 0.5f, 0f); // Top Right
        GL.TexCoord2(332f / 512f, 336f / 512f); GL.Vertex3(-0.5f, -0.5f, 0f); // Bottom Left
        GL.TexCoord2(1f, 336f / 512f); GL.Vertex3(0.5f, -0.5f, 0f); // Bottom Right
        GL.End();
        GL.PopMatrix();
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    public override void Shutdown()
    {
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.DeleteTexture(housesTexture);
        housesTexture = -1;
        GL.DeleteTexture(taxiTexture);
        taxiTexture = -1;
    }
}
