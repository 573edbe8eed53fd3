using System.Drawing;
using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.12 Textures for UI and 1.8.12.1 Implementing a simple UI (On your own): the Repeat scene's world, then
/// a UI pass over it — clear depth so the world never hides the UI, back up both matrices, a pixel-perfect
/// projection ((0, 0) top-left, 1 unit = 1 pixel), the UI, restore. The UI atlas gives the health bar at the
/// top-left and Home | Help | FB anchored to the bottom-right corner. Each step of the section is a scene of its own written out in full, from Game, so its file reads like the book's listing for that step.
/// </summary>
public sealed class TexturedPlanesUI : Game
{
    // The UI atlas rectangles (X, Y, W, H), as printed on ui_atlas.png.
    static readonly Rectangle HealthSource = new(2, 2, 421, 87);
    static readonly Rectangle HomeSource = new(16, 104, 92, 92);
    static readonly Rectangle HelpSource = new(120, 104, 92, 92);
    static readonly Rectangle FacebookSource = new(230, 102, 92, 92);

    Grid grid = null!;
    int taxiTexture = -1;
    int housesTexture = -1;
    int uiTexture = -1;
    Size uiTextureSize;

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
        // 1.8.11: GL's default is already Repeat, but the exercise is about saying so.
        GL.BindTexture(TextureTarget.Texture2D, taxiTexture);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapS, (int)TextureWrapMode.Repeat);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapT, (int)TextureWrapMode.Repeat);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        uiTexture = TextureLoading.LoadGLTexture("Assets/ui_atlas.png", out int width, out int height, false);
        uiTextureSize = new Size(width, height);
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
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(-7.0f, 5.0f, -7.0f), new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        // The grid writes no depth: the houses (S4) reach 1 unit below the floor and are drawn over it.
        GL.Disable(EnableCap.Texture2D);
        GL.Disable(EnableCap.DepthTest);
        grid.Render();
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Texture2D);

        GL.BindTexture(TextureTarget.Texture2D, taxiTexture);
        // UVs from -2 to 2 with Repeat: the picture tiles 4x4.
        GL.Color3(1f, 1f, 1f);
        GL.Begin(PrimitiveType.Triangles);
        GL.TexCoord2(2f, -2f); GL.Vertex3(1f, 4f, 2f);   // Top Right
        GL.TexCoord2(-2f, -2f); GL.Vertex3(1f, 4f, -2f);  // Top Left
        GL.TexCoord2(-2f, 2f); GL.Vertex3(1f, 0f, -2f);  // Bottom Left
        GL.TexCoord2(2f, -2f); GL.Vertex3(1f, 4f, 2f);   // Top Right
        GL.TexCoord2(-2f, 2f); GL.Vertex3(1f, 0f, -2f);  // Bottom Left
        GL.TexCoord2(2f, 2f); GL.Vertex3(1f, 0f, 2f);   // Bottom Right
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

        // The UI pass: clear depth so the world never hides the UI, back up both matrices, a pixel-perfect
        // projection ((0, 0) top-left, 1 unit = 1 pixel), draw the UI, restore.
        GL.Clear(ClearBufferMask.DepthBufferBit);
        GL.MatrixMode(MatrixMode.Projection);
        GL.PushMatrix();
        GL.LoadIdentity();
        GL.Ortho(0, Width, Height, 0, -1, 1);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.PushMatrix();
        GL.LoadIdentity();

        GL.Color3(1f, 1f, 1f); // any other colour tints the UI
        // Health bar top-left at half the atlas size.
        DrawTexture(uiTexture, new Rectangle(10, 10, 210, 43), HealthSource, uiTextureSize);
        // Buttons anchored bottom-right, 10 px from the edges and 10 px apart: Home | Help | FB, FB in the corner.
        const int buttonSpace = 10;
        int top = Height - buttonSpace - FacebookSource.Height;
        int fbLeft = Width - buttonSpace - FacebookSource.Width;
        int helpLeft = fbLeft - buttonSpace - HelpSource.Width;
        int homeLeft = helpLeft - buttonSpace - HomeSource.Width;
        DrawTexture(uiTexture, new Rectangle(homeLeft, top, HomeSource.Width, HomeSource.Height), HomeSource, uiTextureSize);
        DrawTexture(uiTexture, new Rectangle(helpLeft, top, HelpSource.Width, HelpSource.Height), HelpSource, uiTextureSize);
        DrawTexture(uiTexture, new Rectangle(fbLeft, top, FacebookSource.Width, FacebookSource.Height), FacebookSource, uiTextureSize);

        GL.MatrixMode(MatrixMode.Projection);
        GL.PopMatrix();
        GL.MatrixMode(MatrixMode.Modelview);
        GL.PopMatrix();
    }

    /// <summary>
    /// The book's UI utility (1.8.12): draws <paramref name="sourceRect"/> of a texture of <paramref name="sourceImageSize"/>
    /// pixels into <paramref name="screenRect"/> (pixel coordinates, y down, under the pixel-perfect ortho).
    /// </summary>
    static void DrawTexture(int texId, Rectangle screenRect, Rectangle sourceRect, Size sourceImageSize)
    {
        float inverseWidth = 1f / sourceImageSize.Width, inverseHeight = 1f / sourceImageSize.Height;
        float uvLeft = sourceRect.Left * inverseWidth, uvRight = sourceRect.Right * inverseWidth;
        float uvTop = sourceRect.Top * inverseHeight, uvBottom = sourceRect.Bottom * inverseHeight;
        GL.BindTexture(TextureTarget.Texture2D, texId);
        GL.Begin(PrimitiveType.Quads);
        // (L,B) → (R,B) → (R,T) → (L,T) is counter-clockwise on screen with y pointing down: not culled.
        GL.TexCoord2(uvLeft, uvBottom); GL.Vertex2(screenRect.Left, screenRect.Bottom);
        GL.TexCoord2(uvRight, uvBottom); GL.Vertex2(screenRect.Right, screenRect.Bottom);
        GL.TexCoord2(uvRight, uvTop); GL.Vertex2(screenRect.Right, screenRect.Top);
        GL.TexCoord2(uvLeft, uvTop); GL.Vertex2(screenRect.Left, screenRect.Top);
        GL.End();
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    public override void Shutdown()
    {
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.DeleteTexture(uiTexture);
        uiTexture = -1;
        GL.DeleteTexture(housesTexture);
        housesTexture = -1;
        GL.DeleteTexture(taxiTexture);
        taxiTexture = -1;
    }
}
