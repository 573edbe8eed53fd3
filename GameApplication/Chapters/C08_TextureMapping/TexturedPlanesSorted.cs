using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// The fix for S7 that does not depend on the order the code is written in (1.8.13 in small): the houses are
/// listed as S7 lists them, nearest first, and sorted every frame by the distance from the camera to each
/// house's centre, the furthest drawn first. The picture is S6's; without the sort it would be S7's. Each step of the section is a scene of its own written out in full, from Game, so its file reads like the book's listing for that step.
/// </summary>
public sealed class TexturedPlanesSorted : Game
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

        // Listed as S7 lists them, nearest first, and drawn furthest first: the distance from the camera to each
        // house's centre decides, not the order of the code.
        var houses = new List<(Vector3 Position, Action Draw)>
        {
            (new Vector3(-2f, 0.5f, -3f), DrawHouse2),
            (new Vector3(-1f, 0.5f, -1f), DrawHouse1),
        };
        GL.BindTexture(TextureTarget.Texture2D, housesTexture);
        foreach (var house in houses.OrderByDescending(h => Vector3.Distance(new Vector3(-7.0f, 5.0f, -7.0f), h.Position)))
            house.Draw();
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    static void DrawHouse1()
    {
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
    }

    static void DrawHouse2()
    {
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
