using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.5 Specular Mapping in two passes of fixed-function GL: how shiny each texel is comes from a texture
/// (<c>tiles_specular.png</c>: white where puddles make the floor wet, near black where it is dry).
/// <list type="number">
/// <item>Pass 1: the tiled floor lit with ambient and diffuse light only, the tile texture modulating it.</item>
/// <item>Pass 2: the same triangles again, lit with the specular term only (no ambient, no diffuse, no
/// emission), the specular map modulating it, added to pass 1 with <c>BlendFunc(One, One)</c> and
/// <c>DepthFunc(Lequal)</c> so the second pass lands exactly on the first.</item>
/// </list>
/// The highlight of the circling lamp shines on the puddles only: the "wet look". The floor is a fine grid
/// because GL lights per vertex. Key S draws pass 2 without the map: the whole floor shines like plastic.
/// </summary>
public sealed class SpecularMap(bool map = true, bool specular = true) : Game
{
    public const float FloorHalf = 4f;
    const int Cells = 64;

    int tiles = -1, shininess = -1;
    float seconds;
    bool map = map;

    public static readonly Matrix4 View = Matrix4.LookAt(new Vector3(0f, 5.5f, 6.5f), new Vector3(0f, 0f, 0.3f), new Vector3(0f, 1f, 0f));

    public static Matrix4 Projection(int width, int height) => Matrix4.Perspective(55f, width / (float)height, 0.5f, 100f);

    /// <summary>The lamp: 1.5 above the floor, circling the centre at radius 2.5 and 30 degrees a second.</summary>
    public static Vector3 Lamp(float seconds)
    {
        float a = (200f + 30f * seconds) * MathF.PI / 180f;
        return new Vector3(2.5f * MathF.Cos(a), 1.5f, 2.5f * MathF.Sin(a));
    }

    public override void Initialize()
    {
        TextureManager.Instance.Initialize();
        tiles = TextureManager.Instance.LoadTexture("Assets/tiles.png", generateMipmaps: true);
        shininess = TextureManager.Instance.LoadTexture("Assets/tiles_specular.png", generateMipmaps: true);
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Ambient, new[] { 0.25f, 0.25f, 0.25f, 1f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new[] { 0.8f, 0.8f, 0.75f, 1f });
        GL.Light(LightName.Light0, LightParameter.Specular, new[] { 1f, 1f, 1f, 1f });
        GL.Light(LightName.Light0, LightParameter.QuadraticAttenuation, 0.05f);
        // Highlights computed towards the real eye position, not straight down -Z: on a flat floor under a
        // near lamp that is what moves the highlight to where the reflection is.
        GL.LightModel(LightModelParameter.LightModelLocalViewer, 1);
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
        seconds += dTime;
        if (Input.KeyPressed(Key.S)) map = !map;
    }

    /// <summary>The floor as a grid of quads with normals up and texture coordinates 0..1 (one texture over the floor).</summary>
    static void Floor()
    {
        GL.Begin(PrimitiveType.Quads);
        GL.Normal3(0f, 1f, 0f);
        for (int j = 0; j < Cells; j++)
            for (int i = 0; i < Cells; i++)
                foreach (var (di, dj) in new[] { (0, 0), (0, 1), (1, 1), (1, 0) }) // counter-clockwise from above
                {
                    float u = (i + di) / (float)Cells, v = (j + dj) / (float)Cells;
                    GL.TexCoord2(u, v);
                    GL.Vertex3(-FloorHalf + 2 * FloorHalf * u, 0f, -FloorHalf + 2 * FloorHalf * v);
                }
        GL.End();
    }

    public override void Render()
    {
        GL.LoadMatrix(View.OpenGL);
        Vector3 lamp = Lamp(seconds);
        GL.Light(LightName.Light0, LightParameter.Position, new[] { lamp.X, lamp.Y, lamp.Z, 1f });
        GL.Enable(EnableCap.Texture2D);

        // Pass 1: ambient + diffuse, times the tiles.
        GL.Material(MaterialFace.Front, MaterialParameter.AmbientAndDiffuse, new[] { 1f, 1f, 1f, 1f });
        GL.Material(MaterialFace.Front, MaterialParameter.Specular, new[] { 0f, 0f, 0f, 1f });
        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(tiles));
        Floor();

        if (specular)
        {
            // Pass 2: specular only, times the specular map, added on top of pass 1.
            GL.Material(MaterialFace.Front, MaterialParameter.AmbientAndDiffuse, new[] { 0f, 0f, 0f, 1f });
            GL.Material(MaterialFace.Front, MaterialParameter.Specular, new[] { 1f, 1f, 1f, 1f });
            GL.Material(MaterialFace.Front, MaterialParameter.Shininess, 10f);
            GL.LightModel(LightModelParameter.LightModelAmbient, new[] { 0f, 0f, 0f, 1f });
            if (map) GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(shininess));
            else GL.Disable(EnableCap.Texture2D); // the same specular everywhere
            GL.Enable(EnableCap.Blend);
            GL.BlendFunc(BlendingFactorSrc.One, BlendingFactorDest.One);
            GL.DepthFunc(DepthFunction.Lequal);
            GL.DepthMask(false);
            Floor();
            GL.DepthMask(true);
            GL.DepthFunc(DepthFunction.Less);
            GL.Disable(EnableCap.Blend);
            GL.LightModel(LightModelParameter.LightModelAmbient, new[] { 0.2f, 0.2f, 0.2f, 1f }); // GL's default
        }
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.Disable(EnableCap.Texture2D);

        // The lamp itself, a small unlit marker.
        GL.Disable(EnableCap.Lighting);
        GL.Color3(1f, 1f, 0.8f);
        GL.PointSize(6f);
        GL.Begin(PrimitiveType.Points);
        GL.Vertex3(lamp.X, lamp.Y, lamp.Z);
        GL.End();
        GL.PointSize(1f);
        GL.Color3(1f, 1f, 1f);
        GL.Enable(EnableCap.Lighting);
    }

    public override void Shutdown()
    {
        TextureManager.Instance.UnloadTexture(tiles);
        TextureManager.Instance.UnloadTexture(shininess);
        TextureManager.Instance.Shutdown();
        GL.LightModel(LightModelParameter.LightModelLocalViewer, 0);
        GL.Disable(EnableCap.Light0);
        GL.Disable(EnableCap.Lighting);
        GL.Disable(EnableCap.DepthTest);
    }
}
