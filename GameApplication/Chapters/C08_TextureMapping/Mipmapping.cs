using GameFramework.Imaging;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.10 Mip Mapping: a long checkerboard floor receding from the camera, drawn twice side by side. Left:
/// the texture without mipmaps (Linear): far away many texels fall into one pixel and the squares break
/// into moiré and noise ("texel swimming" when moving). Right: the same texture with
/// <c>LinearMipmapLinear</c> and <c>GL.GenerateMipmap</c>: the distance fades smoothly to grey.
/// </summary>
public sealed class Mipmapping : GameFramework.Game
{
    int plainTexture = -1;
    int mipmappedTexture = -1;

    public override void Initialize()
    {
        GL.Enable(EnableCap.Texture2D);
        GL.Enable(EnableCap.DepthTest);
        plainTexture = TextureLoading.LoadGLTexture("Assets/checker.png", out _, out _, false);

        // The book's mip-mapped load: the min filter uses the mip chain; the mag filter has no mipmap mode.
        mipmappedTexture = GL.GenTexture();
        GL.BindTexture(TextureTarget.Texture2D, mipmappedTexture);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.LinearMipmapLinear);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMagFilter, (int)TextureMagFilter.Linear);
        RgbaImage image = Png.Read(GameFramework.TextureManager.ResolvePath("Assets/checker.png"));
        GL.TexImage2D(TextureTarget.Texture2D, 0, PixelInternalFormat.Rgba, image.Width, image.Height, 0,
            PixelFormat.Rgba, PixelType.UnsignedByte, image.Pixels);
        GL.GenerateMipmap(GenerateMipmapTarget.Texture2D); // after the upload: builds every level down to 1x1
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    public override void Render()
    {
        int half = Width / 2;
        DrawFloor(0, half, plainTexture);
        DrawFloor(half, Width - half, mipmappedTexture);
        GL.Viewport(0, 0, Width, Height);
    }

    void DrawFloor(int x, int width, int texture)
    {
        GL.Viewport(x, 0, width, Height);
        GL.MatrixMode(MatrixMode.Projection);
        Matrix4 perspective = Matrix4.Perspective(60.0f, width / (float)Height, 0.01f, 1000.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(0f, 1.5f, 1f), new Vector3(0f, 0f, -12f), new Vector3(0f, 1f, 0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        // 8 units wide, 200 deep; the texture repeats every 2 units, so a square is 0.25 units.
        GL.Color3(1f, 1f, 1f);
        GL.BindTexture(TextureTarget.Texture2D, texture);
        GL.Begin(PrimitiveType.Quads);
        GL.TexCoord2(0f, 0f); GL.Vertex3(-4f, 0f, 0f);
        GL.TexCoord2(4f, 0f); GL.Vertex3(4f, 0f, 0f);
        GL.TexCoord2(4f, 100f); GL.Vertex3(4f, 0f, -200f);
        GL.TexCoord2(0f, 100f); GL.Vertex3(-4f, 0f, -200f);
        GL.End();
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    public override void Shutdown()
    {
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.DeleteTexture(plainTexture);
        GL.DeleteTexture(mipmappedTexture);
    }
}
