using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.15 Terrains. A subdivided plane whose vertices take their Y from a height map
/// (<c>Assets/heightmap.png</c>, 64x64: white = high), lit per vertex with normals from the heights and
/// textured with one tiled grass texture; the camera flies round it. The next scene,
/// <see cref="TerrainMultitexture"/>, draws the same ground with grass and dirt mixed by a mask.
/// </summary>
public sealed class Terrain : Game
{
    /// <summary>How many times the grass texture repeats across the terrain.</summary>
    public const float TextureRepeat = 8f;

    HeightMap map = null!;
    int grass = -1;
    float seconds;

    /// <summary>The flying camera: a circle of radius 22 at height 16 round the centre, 15 degrees a second.</summary>
    public static Matrix4 View(float seconds)
    {
        float angle = (200f + 15f * seconds) * MathF.PI / 180f;
        var eye = new Vector3(22f * MathF.Cos(angle), 16f, 22f * MathF.Sin(angle));
        return Matrix4.LookAt(eye, new Vector3(0f, 2f, 0f), new Vector3(0f, 1f, 0f));
    }

    public static Matrix4 Projection(int width, int height) => Matrix4.Perspective(60f, width / (float)height, 0.5f, 200f);

    /// <summary>Where the sun comes from (a directional light, w = 0), in world space.</summary>
    public static readonly float[] SunDirection = [0.9f, 0.7f, 0.3f, 0f];

    public override void Initialize()
    {
        TextureManager.Instance.Initialize();
        map = new HeightMap("Assets/heightmap.png");
        // Mipmaps: seen from the air, the far grass is minified a lot.
        grass = TextureManager.Instance.LoadTexture("Assets/grass.png", generateMipmaps: true);
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Ambient, new[] { 0.3f, 0.3f, 0.3f, 1f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new[] { 0.9f, 0.9f, 0.85f, 1f });
        // White material: the texture gives the colour, lighting the shading (TexEnv Modulate, the default).
        GL.Material(MaterialFace.Front, MaterialParameter.AmbientAndDiffuse, new[] { 1f, 1f, 1f, 1f });
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Projection(width, height).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime) => seconds += dTime;

    public override void Render()
    {
        GL.LoadMatrix(View(seconds).OpenGL);
        GL.Light(LightName.Light0, LightParameter.Position, SunDirection); // after the view: fixed in the world

        GL.Enable(EnableCap.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(grass));
        // One triangle strip per pair of rows; going along +X with row j first, then row j+1 (further
        // along +Z), keeps the triangles counter-clockwise seen from above, so culling keeps the top.
        for (int j = 0; j < map.Rows - 1; j++)
        {
            GL.Begin(PrimitiveType.TriangleStrip);
            for (int i = 0; i < map.Columns; i++)
            {
                for (int row = j; row <= j + 1; row++)
                {
                    Vector3 n = map.Normal(i, row), p = map.Position(i, row);
                    GL.Normal3(n.X, n.Y, n.Z);
                    GL.TexCoord2(TextureRepeat * i / (map.Columns - 1), TextureRepeat * row / (map.Rows - 1));
                    GL.Vertex3(p.X, p.Y, p.Z);
                }
            }
            GL.End();
        }
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.Disable(EnableCap.Texture2D);
    }

    public override void Shutdown()
    {
        TextureManager.Instance.UnloadTexture(grass);
        TextureManager.Instance.Shutdown();
        GL.Disable(EnableCap.Lighting);
        GL.Disable(EnableCap.Light0);
        GL.Disable(EnableCap.CullFace);
        GL.Disable(EnableCap.DepthTest);
    }
}
