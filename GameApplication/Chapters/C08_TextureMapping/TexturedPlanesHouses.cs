using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.9 step S5 (On your own #2): both houses from one atlas, houses.png, each plane given the normalised UVs
/// of its rectangle. Blending is still off, so the transparent texels around each house show black. Each step of the section is a scene of its own written out in full, from Game, so its file reads like the book's listing for that step.
/// </summary>
public sealed class TexturedPlanesHouses : Game
{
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
        housesTexture = TextureLoading.LoadGLTexture("Assets/houses.png", out _, out _, false);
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
