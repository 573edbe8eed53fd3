using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.9 step S3 (On your own #1): S2 with crazy_taxi.png loaded in Initialize (Linear filters, the chapter's
/// <see cref="TextureLoading.LoadGLTexture"/> of 1.8.5; the book asks for no further helper here), bound before
/// <c>GL.Begin</c>, a UV on each vertex of the quad so the picture is upright and unmirrored, unbound after, and
/// deleted in Shutdown. Each step of the section is a scene of its own written out in full, from Game, so its file reads like the book's listing for that step.
/// </summary>
public sealed class TexturedPlanesTaxi : Game
{
    Grid grid = null!;
    int taxiTexture = -1;

    public override void Initialize()
    {
        grid = new Grid(true);
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        GL.Enable(EnableCap.Texture2D);
        taxiTexture = TextureLoading.LoadGLTexture("Assets/crazy_taxi.png", out _, out _, false);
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
    }

    public override void Shutdown()
    {
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.DeleteTexture(taxiTexture);
        taxiTexture = -1;
    }
}
