using System.Drawing;
using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.12 Textures for UI and 1.8.12.1 Implementing a simple UI (On your own): the Repeat scene's world, then
/// a UI pass over it — clear depth so the world never hides the UI, back up both matrices, a pixel-perfect
/// projection ((0, 0) top-left, 1 unit = 1 pixel), <see cref="RenderUI"/>, restore. The UI atlas gives the
/// health bar at the top-left and Home | Help | FB anchored to the bottom-right corner.
/// </summary>
public class TexturedPlanesUI : TexturedPlanesRepeat
{
    // The UI atlas rectangles (X, Y, W, H), as printed on ui_atlas.png.
    static readonly Rectangle HealthSource = new(2, 2, 421, 87);
    static readonly Rectangle HomeSource = new(16, 104, 92, 92);
    static readonly Rectangle HelpSource = new(120, 104, 92, 92);
    static readonly Rectangle FacebookSource = new(230, 102, 92, 92);

    int uiTexture = -1;
    Size uiTextureSize;

    public override void Initialize()
    {
        base.Initialize();
        uiTexture = TextureLoading.LoadGLTexture("Assets/ui_atlas.png", out int width, out int height, false);
        uiTextureSize = new Size(width, height);
    }

    public override void Render()
    {
        base.Render(); // the camera and RenderWorld

        GL.Clear(ClearBufferMask.DepthBufferBit);
        GL.MatrixMode(MatrixMode.Projection);
        GL.PushMatrix();
        GL.LoadIdentity();
        GL.Ortho(0, Width, Height, 0, -1, 1);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.PushMatrix();
        GL.LoadIdentity();

        RenderUI();

        GL.MatrixMode(MatrixMode.Projection);
        GL.PopMatrix();
        GL.MatrixMode(MatrixMode.Modelview);
        GL.PopMatrix();
    }

    protected void RenderUI()
    {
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
    }

    /// <summary>
    /// The book's UI utility: draws <paramref name="sourceRect"/> of a texture of <paramref name="sourceImageSize"/>
    /// pixels into <paramref name="screenRect"/> (pixel coordinates, y down, under the pixel-perfect ortho).
    /// </summary>
    public static void DrawTexture(int texId, Rectangle screenRect, Rectangle sourceRect, Size sourceImageSize)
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
        base.Shutdown();
    }
}
