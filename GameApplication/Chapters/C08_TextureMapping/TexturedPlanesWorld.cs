using System.Drawing;
using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using Grid = GameApplication.Chapters.C05_Transformations.Grid;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>How far the book's <c>TexturedPlanes</c> (1.8.9–1.8.12) has been built up.</summary>
public enum TexturedPlanesStage
{
    /// <summary>S1: the solid grid only.</summary>
    Grid = 1,
    /// <summary>S2: a white quad on the plane x = 1.</summary>
    WhiteQuad,
    /// <summary>S3: the taxi texture on the quad.</summary>
    Taxi,
    /// <summary>S4: two white house planes.</summary>
    WhiteHouses,
    /// <summary>S5: the houses textured from one atlas, blending still off: black surroundings.</summary>
    TexturedHouses,
    /// <summary>S6: blending on: transparent surroundings.</summary>
    Blended,
    /// <summary>S7: the nearer house drawn first: its transparent texels still hide the far house.</summary>
    WrongOrder,
    /// <summary>The fix for S7 that works for any camera: sort the houses far to near each frame.</summary>
    Sorted,
    /// <summary>1.8.10 follow-along: mipmaps on the world's textures.</summary>
    Mipmapped,
    /// <summary>1.8.11 on your own: taxi UVs from -2 to 2 with Repeat wrapping: 4x4 tiles.</summary>
    Repeat,
    /// <summary>1.8.12.1 on your own: the Repeat world with the UI atlas drawn over it in pixel coordinates.</summary>
    UI,
}

/// <summary>
/// The world of the book's <c>TexturedPlanes</c> scene (1.8.9 onwards) at a given stage: the solid grid seen
/// from (-7, 5, -7), the taxi quad on x = 1 and two house planes from one atlas, plus the UI overlay of
/// 1.8.12. A separate class so later scenes (the snow of 1.9) can draw the same world and UI around their own
/// content. Textures come from <see cref="TextureManager.Instance"/>, which the owner initialises first.
/// </summary>
public sealed class TexturedPlanesWorld(TexturedPlanesStage stage)
{
    public TexturedPlanesStage Stage { get; } = stage;

    /// <summary>The camera of every stage.</summary>
    public static readonly Vector3 CameraPosition = new(-7.0f, 5.0f, -7.0f);
    public static Matrix4 View => Matrix4.LookAt(CameraPosition, new Vector3(0, 0, 0), new Vector3(0, 1, 0));

    // The houses' rectangles in houses.png (X, Y, W, H), as printed on the atlas.
    static readonly Rectangle House1 = new(0, 0, 186, 326);
    static readonly Rectangle House2 = new(332, 0, 180, 336);
    // The UI atlas rectangles.
    static readonly Rectangle HealthSource = new(2, 2, 421, 87);
    static readonly Rectangle HomeSource = new(16, 104, 92, 92);
    static readonly Rectangle HelpSource = new(120, 104, 92, 92);
    static readonly Rectangle FacebookSource = new(230, 102, 92, 92);

    int taxiTexture = -1;
    int housesTexture = -1;
    int uiTexture = -1;

    bool At(TexturedPlanesStage s) => Stage >= s;

    public void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        GL.Enable(EnableCap.Texture2D);
        bool mipmaps = At(TexturedPlanesStage.Mipmapped);
        if (At(TexturedPlanesStage.Taxi))
        {
            taxiTexture = TextureManager.Instance.LoadTexture("Assets/crazy_taxi.png", generateMipmaps: mipmaps);
            if (At(TexturedPlanesStage.Repeat))
            {
                // GL's default is already Repeat, but the exercise is about saying so.
                GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(taxiTexture));
                GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapS, (int)TextureWrapMode.Repeat);
                GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapT, (int)TextureWrapMode.Repeat);
                GL.BindTexture(TextureTarget.Texture2D, 0);
            }
        }
        if (At(TexturedPlanesStage.TexturedHouses))
            housesTexture = TextureManager.Instance.LoadTexture("Assets/houses.png", generateMipmaps: mipmaps);
        if (At(TexturedPlanesStage.UI))
            uiTexture = TextureManager.Instance.LoadTexture("Assets/ui_atlas.png");
        if (At(TexturedPlanesStage.Blended))
        {
            GL.Enable(EnableCap.Blend);
            GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
        }
    }

    /// <summary>The standard projection of the book's scenes: 60° vertical field of view, near 0.01, far 1000.</summary>
    public static void SetProjection(int width, int height)
    {
        GL.MatrixMode(MatrixMode.Projection);
        float aspect = width / (float)height;
        Matrix4 perspective = Matrix4.Perspective(60.0f, aspect, 0.01f, 1000.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    /// <summary>Loads the camera into the modelview matrix.</summary>
    public static void LoadView() => GL.LoadMatrix(Matrix4.Transpose(View).Matrix);

    /// <summary>Draws the world; the modelview must hold <see cref="View"/>.</summary>
    public void RenderWorld()
    {
        // The grid writes no depth: the houses reach 1 unit below the floor and are drawn over it.
        GL.Disable(EnableCap.Texture2D);
        GL.Disable(EnableCap.DepthTest);
        new Grid(true).Render();
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Texture2D);

        if (!At(TexturedPlanesStage.WhiteQuad)) return;
        RenderTaxi();

        if (!At(TexturedPlanesStage.WhiteHouses)) return;
        if (Stage == TexturedPlanesStage.WhiteHouses) GL.Disable(EnableCap.Texture2D); // no house texture yet
        GL.BindTexture(TextureTarget.Texture2D, housesTexture < 0 ? 0 : TextureManager.Instance.GetGLHandle(housesTexture));
        if (Stage == TexturedPlanesStage.WrongOrder)
        {
            RenderHouse2(); // the nearer house first: the artefact
            RenderHouse1();
        }
        else if (At(TexturedPlanesStage.Sorted))
        {
            // Far to near, by distance from the camera to each house's centre.
            var houses = new List<(float Distance, Action Draw)>
            {
                (Vector3.Distance(CameraPosition, House1Position), RenderHouse1),
                (Vector3.Distance(CameraPosition, House2Position), RenderHouse2),
            };
            foreach (var house in houses.OrderByDescending(h => h.Distance)) house.Draw();
        }
        else
        {
            RenderHouse1(); // the further house first, as the book writes it
            RenderHouse2();
        }
        GL.BindTexture(TextureTarget.Texture2D, 0);
        if (Stage == TexturedPlanesStage.WhiteHouses) GL.Enable(EnableCap.Texture2D);
    }

    void RenderTaxi()
    {
        // From this camera z = -2 is screen-left: TexCoord2(0, 0), the image's top-left, goes at (1, 4, -2).
        float uvMin = At(TexturedPlanesStage.Repeat) ? -2f : 0f;
        float uvMax = At(TexturedPlanesStage.Repeat) ? 2f : 1f;
        GL.Color3(1f, 1f, 1f);
        GL.BindTexture(TextureTarget.Texture2D, taxiTexture < 0 ? 0 : TextureManager.Instance.GetGLHandle(taxiTexture));
        GL.Begin(PrimitiveType.Triangles);
        GL.TexCoord2(uvMax, uvMin); GL.Vertex3(1f, 4f, 2f);   // Top Right
        GL.TexCoord2(uvMin, uvMin); GL.Vertex3(1f, 4f, -2f);  // Top Left
        GL.TexCoord2(uvMin, uvMax); GL.Vertex3(1f, 0f, -2f);  // Bottom Left
        GL.TexCoord2(uvMax, uvMin); GL.Vertex3(1f, 4f, 2f);   // Top Right
        GL.TexCoord2(uvMin, uvMax); GL.Vertex3(1f, 0f, -2f);  // Bottom Left
        GL.TexCoord2(uvMax, uvMax); GL.Vertex3(1f, 0f, 2f);   // Bottom Right
        GL.End();
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    /// <summary>The centres of the house planes (their translations).</summary>
    public static readonly Vector3 House1Position = new(-1f, 0.5f, -1f);
    public static readonly Vector3 House2Position = new(-2f, 0.5f, -3f);

    void RenderHouse1() => RenderHouse(House1Position, 0.57f, House1); // 186 / 326 ≈ 0.57 keeps the art's aspect
    void RenderHouse2() => RenderHouse(House2Position, 0.53f, House2); // 180 / 336 ≈ 0.53

    void RenderHouse(Vector3 position, float aspect, Rectangle source)
    {
        // Normalise the atlas rectangle (the book's v-down convention: v = 0 is the image's top).
        float uL = source.Left / 512f, uR = source.Right / 512f;
        float vT = source.Top / 512f, vB = source.Bottom / 512f;
        GL.Color3(1f, 1f, 1f);
        GL.PushMatrix();
        GL.Translate(position.X, position.Y, position.Z);
        GL.Rotate(-130f, 0f, 1f, 0f);
        GL.Scale(aspect, 1f, 1f);
        GL.Scale(3f, 3f, 3f);
        GL.Begin(PrimitiveType.Triangles);
        GL.TexCoord2(uR, vT); GL.Vertex3(0.5f, 0.5f, 0f);   // Top Right
        GL.TexCoord2(uL, vT); GL.Vertex3(-0.5f, 0.5f, 0f);  // Top Left
        GL.TexCoord2(uL, vB); GL.Vertex3(-0.5f, -0.5f, 0f); // Bottom Left
        GL.TexCoord2(uR, vT); GL.Vertex3(0.5f, 0.5f, 0f);   // Top Right
        GL.TexCoord2(uL, vB); GL.Vertex3(-0.5f, -0.5f, 0f); // Bottom Left
        GL.TexCoord2(uR, vB); GL.Vertex3(0.5f, -0.5f, 0f);  // Bottom Right
        GL.End();
        GL.PopMatrix();
    }

    /// <summary>
    /// The UI pass (1.8.12): clear depth so the world never hides the UI, back up both matrices, set a
    /// pixel-perfect projection (0,0 top-left, 1 unit = 1 pixel), draw, restore. Only in the UI stage.
    /// </summary>
    public void RenderUI(int screenWidth, int screenHeight)
    {
        if (!At(TexturedPlanesStage.UI)) return;
        GL.Clear(ClearBufferMask.DepthBufferBit);
        GL.MatrixMode(MatrixMode.Projection);
        GL.PushMatrix();
        GL.LoadIdentity();
        GL.Ortho(0, screenWidth, screenHeight, 0, -1, 1);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.PushMatrix();
        GL.LoadIdentity();

        var atlasSize = TextureManager.Instance.GetTextureSize(uiTexture);
        int atlas = TextureManager.Instance.GetGLHandle(uiTexture);
        GL.Color3(1f, 1f, 1f); // any other colour tints the UI
        // Health bar top-left at half the atlas size.
        DrawTexture(atlas, new Rectangle(10, 10, 210, 43), HealthSource, atlasSize);
        // Buttons anchored bottom-right, 10 px from the edges and 10 px apart: Home | Help | FB, FB in the corner.
        const int buttonSpace = 10;
        int top = screenHeight - buttonSpace - FacebookSource.Height;
        int fbLeft = screenWidth - buttonSpace - FacebookSource.Width;
        int helpLeft = fbLeft - buttonSpace - HelpSource.Width;
        int homeLeft = helpLeft - buttonSpace - HomeSource.Width;
        DrawTexture(atlas, new Rectangle(homeLeft, top, HomeSource.Width, HomeSource.Height), HomeSource, atlasSize);
        DrawTexture(atlas, new Rectangle(helpLeft, top, HelpSource.Width, HelpSource.Height), HelpSource, atlasSize);
        DrawTexture(atlas, new Rectangle(fbLeft, top, FacebookSource.Width, FacebookSource.Height), FacebookSource, atlasSize);

        GL.MatrixMode(MatrixMode.Projection);
        GL.PopMatrix();
        GL.MatrixMode(MatrixMode.Modelview);
        GL.PopMatrix();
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

    public void Shutdown()
    {
        foreach (var handle in new[] { taxiTexture, housesTexture, uiTexture })
            if (handle >= 0) TextureManager.Instance.UnloadTexture(handle);
        taxiTexture = housesTexture = uiTexture = -1;
    }
}
