using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.4 Normal Mapping, per pixel, in fixed-function OpenGL 1.3 (the book says it needs modern OpenGL).
/// <c>bricks_normal.png</c> stores a normal per texel (R, G, B = (X, Y, Z + 1) / 2, in the surface's own
/// "tangent" space: X along the picture's right, Y up the picture, Z out of it). The light's direction in
/// that same space goes into the primary colour, encoded the same way, and the texture combiner
/// <c>GL_DOT3_RGB</c> (ARB_texture_env_dot3) computes 4·((N − ½)·(L − ½)) = N·L for every pixel: the
/// diffuse term, per pixel. A second unit adds the ambient (a constant colour, <c>GL_ADD</c>), a third
/// multiplies in the brick colours: (N·L + ambient) × brick, as GL's own lighting does per vertex.
/// Left: DOT3 bump mapping, the bevels of the bricks catch the light as it circles. Right: the same
/// textured quad lit per vertex by GL's lighting with its one normal: flat, whatever the light does.
/// For a flat quad facing the screen, tangent space is screen space; on a curved mesh each vertex
/// would need the light turned into its own tangent frame before it goes into the colour.
/// </summary>
public sealed class NormalMapping : Game
{
    /// <summary>The light's height above the surface, in degrees.</summary>
    public const float Elevation = 35f;

    /// <summary>The light from everywhere, on both quads: without it a bevel facing away from the light is black,
    /// with it the bricks' colour shows there and the bevels read on the dark side too.</summary>
    public const float Ambient = 0.3f;

    int normalMap = -1, bricks = -1;
    float seconds;

    /// <summary>The direction to the light in tangent space (X right, Y up the picture, Z out): circling at 40 degrees a second.</summary>
    public static Vector3 LightDirection(float seconds)
    {
        float a = (30f + 40f * seconds) * MathF.PI / 180f, e = Elevation * MathF.PI / 180f;
        return new Vector3(MathF.Cos(e) * MathF.Cos(a), MathF.Cos(e) * MathF.Sin(a), MathF.Sin(e));
    }

    /// <summary>Quad <paramref name="i"/> (0 = DOT3, 1 = vertex lit) in pixels from the top-left: left, top, side.</summary>
    public static (float Left, float Top, float Size) Quad(int i, int width, int height)
    {
        float size = MathF.Min(width * 0.44f, height * 0.8f);
        float centre = width * (i == 0 ? 0.25f : 0.75f);
        return (centre - size / 2, (height - size) / 2, size);
    }

    public override void Initialize()
    {
        TextureManager.Instance.Initialize();
        normalMap = TextureManager.Instance.LoadTexture("Assets/bricks_normal.png");
        bricks = TextureManager.Instance.LoadTexture("Assets/bricks.png");
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        GL.Ortho(0, width, height, 0, -1, 1); // pixels, y down
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
    }

    public override void Update(float dTime) => seconds += dTime;

    public override void Render()
    {
        Vector3 light = LightDirection(seconds);

        // ---- left: DOT3 ----
        // Unit 0: the normal map, combined as DOT3_RGB(texture, primary colour).
        GL.ActiveTexture(TextureUnit.Texture0);
        GL.Enable(EnableCap.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(normalMap));
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Combine);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.CombineRgb, (int)TextureEnvModeCombine.Dot3Rgb);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Source0Rgb, (int)TextureEnvModeSource.Texture);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Src1Rgb, (int)TextureEnvModeSource.PrimaryColor);
        // Unit 1: N·L + the ambient, a constant colour (ADD(previous, constant)). A unit runs only with a texture
        // enabled, so the bricks are bound here too; this stage does not read them.
        GL.ActiveTexture(TextureUnit.Texture1);
        GL.Enable(EnableCap.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(bricks));
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Combine);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.CombineRgb, (int)TextureEnvModeCombine.Add);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Source0Rgb, (int)TextureEnvModeSource.Previous);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.Src1Rgb, (int)TextureEnvModeSource.Constant);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvColor, new[] { Ambient, Ambient, Ambient, 1f });
        // Unit 2: the bricks' colour times that (plain Modulate: previous × texture).
        GL.ActiveTexture(TextureUnit.Texture2);
        GL.Enable(EnableCap.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(bricks));
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Modulate);

        // The light vector, from -1..1 to the colour range 0..1; lighting is off, so this is the primary colour.
        GL.Color3((light.X + 1f) / 2f, (light.Y + 1f) / 2f, (light.Z + 1f) / 2f);
        var (left, top, size) = Quad(0, Width, Height);
        GL.Begin(PrimitiveType.Quads);
        foreach (var (u, v) in new[] { (0f, 0f), (0f, 1f), (1f, 1f), (1f, 0f) })
        {
            GL.MultiTexCoord2(TextureUnit.Texture0, u, v);
            GL.MultiTexCoord2(TextureUnit.Texture1, u, v);
            GL.MultiTexCoord2(TextureUnit.Texture2, u, v);
            GL.Vertex2(left + u * size, top + v * size);
        }
        GL.End();

        // Back to one unit with Modulate.
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.Disable(EnableCap.Texture2D);
        GL.ActiveTexture(TextureUnit.Texture1);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvColor, new[] { 0f, 0f, 0f, 0f });
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Modulate);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.Disable(EnableCap.Texture2D);
        GL.ActiveTexture(TextureUnit.Texture0);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Modulate);

        // ---- right: the same bricks, lit per vertex ----
        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(bricks));
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        // Eye space here is pixel space: x right, y down the screen, z towards the viewer.
        GL.Light(LightName.Light0, LightParameter.Position, new[] { light.X, -light.Y, light.Z, 0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, new[] { 0f, 0f, 0f, 1f });
        GL.LightModel(LightModelParameter.LightModelAmbient, new[] { Ambient, Ambient, Ambient, 1f }); // the same ambient
        GL.Material(MaterialFace.FrontAndBack, MaterialParameter.AmbientAndDiffuse, new[] { 1f, 1f, 1f, 1f });
        (left, top, size) = Quad(1, Width, Height);
        GL.Begin(PrimitiveType.Quads);
        GL.Normal3(0f, 0f, 1f);
        foreach (var (u, v) in new[] { (0f, 0f), (0f, 1f), (1f, 1f), (1f, 0f) })
        {
            GL.TexCoord2(u, v);
            GL.Vertex2(left + u * size, top + v * size);
        }
        GL.End();
        GL.LightModel(LightModelParameter.LightModelAmbient, new[] { 0.2f, 0.2f, 0.2f, 1f }); // GL's default
        GL.Disable(EnableCap.Light0);
        GL.Disable(EnableCap.Lighting);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.Disable(EnableCap.Texture2D);
        GL.Color3(1f, 1f, 1f);
    }

    public override void Shutdown()
    {
        TextureManager.Instance.UnloadTexture(normalMap);
        TextureManager.Instance.UnloadTexture(bricks);
        TextureManager.Instance.Shutdown();
    }
}
