using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.6 Ambient Occlusion, baked. Four boxes stand on a tiled floor. <c>ao_floor.png</c> holds, for every
/// point of the floor, how much of the sky the boxes leave open (computed once by the project's asset
/// generator, <c>Tools/AssetGen</c>, by casting rays from the floor): white in the open, dark in the corners
/// next to the boxes and under them. The floor is drawn with two texture units: unit 0 the tiles, modulated
/// by the lighting as usual; unit 1 the AO map, Modulate again, so the soft contact shadows darken the lit
/// floor. Key O turns the AO unit off and on; the difference is exactly the map.
/// </summary>
public sealed class AmbientOcclusion(bool occlusion = true) : Game
{
    /// <summary>The boxes the AO map was baked for: min corner x, z, then width (x), depth (z), height (y).
    /// The same list as the generator's; a test holds the two together.</summary>
    public static readonly (float X, float Z, float W, float D, float H)[] Boxes =
    [
        (-3.0f, -2.5f, 2.0f, 2.0f, 2.0f),
        (0.5f, -3.0f, 2.5f, 1.5f, 1.0f),
        (-1.0f, 0.8f, 1.2f, 1.2f, 3.0f),
        (1.8f, 0.5f, 1.5f, 2.5f, 0.6f),
    ];

    /// <summary>The floor is the square [-FloorHalf, FloorHalf] on X and Z, the AO map laid on it once.</summary>
    public const float FloorHalf = 4f;

    int tiles = -1, ao = -1;
    bool occlusion = occlusion;

    public bool OcclusionOn => occlusion;

    public static readonly Matrix4 View = Matrix4.LookAt(new Vector3(6.5f, 7.5f, 8.5f), new Vector3(0f, 0.3f, 0f), new Vector3(0f, 1f, 0f));

    public static Matrix4 Projection(int width, int height) => Matrix4.Perspective(50f, width / (float)height, 0.5f, 100f);

    public override void Initialize()
    {
        TextureManager.Instance.Initialize();
        tiles = TextureManager.Instance.LoadTexture("Assets/tiles.png", generateMipmaps: true);
        ao = TextureManager.Instance.LoadTexture("Assets/ao_floor.png");
        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(ao));
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapS, (int)TextureWrapMode.ClampToEdge);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapT, (int)TextureWrapMode.ClampToEdge);
        GL.BindTexture(TextureTarget.Texture2D, 0);

        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        // Mostly ambient light: ambient occlusion is about the light that comes from everywhere.
        GL.Light(LightName.Light0, LightParameter.Ambient, new[] { 0.7f, 0.7f, 0.7f, 1f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new[] { 0.35f, 0.35f, 0.35f, 1f });
        GL.Enable(EnableCap.ColorMaterial); // GL.Color sets ambient and diffuse
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Projection(width, height).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime)
    {
        if (Input.KeyPressed(Key.O)) occlusion = !occlusion;
    }

    public override void Render()
    {
        GL.LoadMatrix(View.OpenGL);
        GL.Light(LightName.Light0, LightParameter.Position, new[] { 0.3f, 1f, 0.5f, 0f });

        // The floor: tiles on unit 0, the AO map on unit 1, both Modulate.
        GL.ActiveTexture(TextureUnit.Texture0);
        GL.Enable(EnableCap.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(tiles));
        if (occlusion)
        {
            GL.ActiveTexture(TextureUnit.Texture1);
            GL.Enable(EnableCap.Texture2D);
            GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(ao));
            GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Modulate);
        }
        GL.Color3(1f, 1f, 1f);
        GL.Begin(PrimitiveType.Quads);
        GL.Normal3(0f, 1f, 0f);
        // Counter-clockwise from above; the AO map's row 0 is z = -FloorHalf, its column 0 x = -FloorHalf.
        foreach (var (x, z) in new[] { (-1f, -1f), (-1f, 1f), (1f, 1f), (1f, -1f) })
        {
            GL.MultiTexCoord2(TextureUnit.Texture0, (x + 1f) / 2f, (z + 1f) / 2f); // 4x4 tiles of 2 units
            GL.MultiTexCoord2(TextureUnit.Texture1, (x + 1f) / 2f, (z + 1f) / 2f);
            GL.Vertex3(x * FloorHalf, 0f, z * FloorHalf);
        }
        GL.End();
        if (occlusion)
        {
            GL.BindTexture(TextureTarget.Texture2D, 0);
            GL.Disable(EnableCap.Texture2D);
            GL.ActiveTexture(TextureUnit.Texture0);
        }
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.Disable(EnableCap.Texture2D);

        // The boxes, plain and lit.
        GL.Color3(0.85f, 0.8f, 0.7f);
        foreach (var box in Boxes)
        {
            GL.PushMatrix();
            GL.Translate(box.X + box.W / 2f, box.H / 2f, box.Z + box.D / 2f);
            GL.Scale(box.W / 2f, box.H / 2f, box.D / 2f); // the unit cube spans -1..1
            GL.Enable(EnableCap.Normalize); // scaled normals
            Primitives.Cube();
            GL.Disable(EnableCap.Normalize);
            GL.PopMatrix();
        }
        GL.Color3(1f, 1f, 1f);
    }

    public override void Shutdown()
    {
        TextureManager.Instance.UnloadTexture(tiles);
        TextureManager.Instance.UnloadTexture(ao);
        TextureManager.Instance.Shutdown();
        GL.Disable(EnableCap.ColorMaterial);
        GL.Disable(EnableCap.Light0);
        GL.Disable(EnableCap.Lighting);
        GL.Disable(EnableCap.DepthTest);
    }
}
