using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>What the dirt stage of <see cref="TerrainMultitexture"/> does: the lesson, or one texture alone.</summary>
public enum TerrainLayers { Mixed, GrassOnly, DirtOnly }

/// <summary>
/// 1.11.1 Multi-Texturing: the book's "dirt and grass on terrains". The terrain of <see cref="Terrain"/>
/// drawn once with four texture units (GL 1.3 / ARB_multitexture) whose texture environments are chained
/// with <c>GL_COMBINE</c> (ARB_texture_env_combine). Each unit takes the previous unit's result and
/// does one thing:
/// <list type="number">
/// <item>unit 0, the mask (<c>terrain_mask.png</c>, once over the terrain): its alpha becomes the result's alpha;</item>
/// <item>unit 1, grass (tiled): its colour becomes the result's colour, the mask's alpha passes on;</item>
/// <item>unit 2, dirt (tiled): <c>INTERPOLATE</c> — dirt × mask + grass × (1 − mask);</item>
/// <item>unit 3: <c>MODULATE</c> by the primary colour, the per-vertex lighting.</item>
/// </list>
/// Lighting comes last because a stage can interpolate or multiply, not both. Keys 1, 2, 3 switch the dirt
/// stage to grass only, dirt only, and back to the mix.
/// </summary>
public sealed class TerrainMultitexture(TerrainLayers layers = TerrainLayers.Mixed) : Game
{
    HeightMap map = null!;
    int mask = -1, grass = -1, dirt = -1;
    float seconds;
    TerrainLayers layers = layers;

    public override void Initialize()
    {
        TextureManager.Instance.Initialize();
        map = new HeightMap("Assets/heightmap.png");
        mask = TextureManager.Instance.LoadTexture("Assets/terrain_mask.png");
        grass = TextureManager.Instance.LoadTexture("Assets/grass.png", generateMipmaps: true);
        dirt = TextureManager.Instance.LoadTexture("Assets/dirt.png", generateMipmaps: true);
        // The mask covers the terrain exactly once: clamp it, so the far edge does not blend with the near one.
        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(mask));
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapS, (int)TextureWrapMode.ClampToEdge);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapT, (int)TextureWrapMode.ClampToEdge);
        GL.BindTexture(TextureTarget.Texture2D, 0);

        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Ambient, new[] { 0.3f, 0.3f, 0.3f, 1f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new[] { 0.9f, 0.9f, 0.85f, 1f });
        GL.Material(MaterialFace.Front, MaterialParameter.AmbientAndDiffuse, new[] { 1f, 1f, 1f, 1f });
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Terrain.Projection(width, height).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime)
    {
        seconds += dTime;
        if (Input.KeyPressed(Key.Number1)) layers = TerrainLayers.GrassOnly;
        if (Input.KeyPressed(Key.Number2)) layers = TerrainLayers.DirtOnly;
        if (Input.KeyPressed(Key.Number3)) layers = TerrainLayers.Mixed;
    }

    /// <summary>Binds a texture to a unit, enables it, and sets the unit's environment to <c>GL_COMBINE</c>.</summary>
    static void BeginUnit(TextureUnit unit, int glTexture)
    {
        GL.ActiveTexture(unit);
        GL.Enable(EnableCap.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, glTexture);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Combine);
    }

    public override void Render()
    {
        GL.LoadMatrix(Terrain.View(seconds).OpenGL);
        GL.Light(LightName.Light0, LightParameter.Position, Terrain.SunDirection);

        // (OpenTK 2.0 spells the source names Source0Rgb, Src1Rgb, Src2Rgb, Src0Alpha: all GL_SRCn_RGB/ALPHA.)
        // Unit 0, the mask: colour = primary (unused), alpha = the mask's alpha.
        BeginUnit(TextureUnit.Texture0, TextureManager.Instance.GetGLHandle(mask));
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.CombineRgb, (int)TextureEnvModeCombine.Replace);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Source0Rgb, (int)TextureEnvModeSource.PrimaryColor);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.CombineAlpha, (int)TextureEnvModeCombine.Replace);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Src0Alpha, (int)TextureEnvModeSource.Texture);

        // Unit 1, grass: colour = grass, alpha = previous (the mask).
        BeginUnit(TextureUnit.Texture1, TextureManager.Instance.GetGLHandle(grass));
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.CombineRgb, (int)TextureEnvModeCombine.Replace);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Source0Rgb, (int)TextureEnvModeSource.Texture);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.CombineAlpha, (int)TextureEnvModeCombine.Replace);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Src0Alpha, (int)TextureEnvModeSource.Previous);

        // Unit 2, dirt: Arg0 * Arg2 + Arg1 * (1 - Arg2) with Arg0 = dirt, Arg1 = previous (grass),
        // Arg2 = previous alpha (the mask).
        BeginUnit(TextureUnit.Texture2, TextureManager.Instance.GetGLHandle(dirt));
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.CombineRgb, (int)(layers switch
        {
            TerrainLayers.Mixed => TextureEnvModeCombine.Interpolate,
            _ => TextureEnvModeCombine.Replace, // Replace with Arg0
        }));
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Source0Rgb,
            (int)(layers == TerrainLayers.GrassOnly ? TextureEnvModeSource.Previous : TextureEnvModeSource.Texture));
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Src1Rgb, (int)TextureEnvModeSource.Previous);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Src2Rgb, (int)TextureEnvModeSource.Previous);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Operand2Rgb, (int)TextureEnvModeOperandRgb.SrcAlpha);

        // Unit 3: previous times the lit vertex colour. A unit only runs with a texture enabled, so the dirt
        // is bound again; this stage does not read it.
        BeginUnit(TextureUnit.Texture3, TextureManager.Instance.GetGLHandle(dirt));
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.CombineRgb, (int)TextureEnvModeCombine.Modulate);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Source0Rgb, (int)TextureEnvModeSource.Previous);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Src1Rgb, (int)TextureEnvModeSource.PrimaryColor);

        // Every vertex gets a coordinate per unit: the mask once over the terrain, grass and dirt tiled.
        for (int j = 0; j < map.Rows - 1; j++)
        {
            GL.Begin(PrimitiveType.TriangleStrip);
            for (int i = 0; i < map.Columns; i++)
                for (int row = j; row <= j + 1; row++)
                {
                    float u = i / (map.Columns - 1f), v = row / (map.Rows - 1f);
                    Vector3 n = map.Normal(i, row), p = map.Position(i, row);
                    GL.Normal3(n.X, n.Y, n.Z);
                    GL.MultiTexCoord2(TextureUnit.Texture0, u, v);
                    GL.MultiTexCoord2(TextureUnit.Texture1, Terrain.TextureRepeat * u, Terrain.TextureRepeat * v);
                    GL.MultiTexCoord2(TextureUnit.Texture2, Terrain.TextureRepeat * u, Terrain.TextureRepeat * v);
                    GL.Vertex3(p.X, p.Y, p.Z);
                }
            GL.End();
        }

        // Put every unit back as GL starts: Modulate, nothing bound, disabled, unit 0 active.
        foreach (var unit in new[] { TextureUnit.Texture3, TextureUnit.Texture2, TextureUnit.Texture1, TextureUnit.Texture0 })
        {
            GL.ActiveTexture(unit);
            GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Modulate);
            GL.BindTexture(TextureTarget.Texture2D, 0);
            GL.Disable(EnableCap.Texture2D);
        }
    }

    public override void Shutdown()
    {
        foreach (var texture in new[] { mask, grass, dirt }) TextureManager.Instance.UnloadTexture(texture);
        TextureManager.Instance.Shutdown();
        GL.Disable(EnableCap.Lighting);
        GL.Disable(EnableCap.Light0);
        GL.Disable(EnableCap.CullFace);
        GL.Disable(EnableCap.DepthTest);
    }
}
