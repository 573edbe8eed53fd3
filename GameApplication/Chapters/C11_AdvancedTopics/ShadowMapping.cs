using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.10 Shadow Mapping, in GL 1.x with <c>GL_ARB_depth_texture</c> and <c>GL_ARB_shadow</c>:
/// <list type="number">
/// <item>render the scene from the light and copy the <b>depth</b> buffer (not a colour buffer, as the book
/// says) into a depth texture with <c>CopyTexSubImage2D</c>;</item>
/// <item>render the scene from the camera with ambient light only;</item>
/// <item>render it again lit, with the depth texture projected from the light: eye-linear <c>TexGen</c>
/// hands each vertex its world position (the planes are set under the camera's view, which GL undoes), the
/// texture matrix takes it to the light's clip space and then to 0..1. With
/// <c>TEXTURE_COMPARE_MODE = COMPARE_R_TO_TEXTURE</c> the texture answers r ≤ stored depth: 1 when the
/// point is as near to the light as the nearest surface the light sees, 0 when it is <b>farther</b> — then
/// something is between it and the light and it is in shadow (the book has the comparison backwards). The
/// alpha test drops the shadowed fragments, so the ambient picture shows there.</item>
/// </list>
/// A surface compared with its own depth, stored at the map's resolution and precision, is "farther than
/// itself" on about half its pixels: shadow acne. <c>PolygonOffset</c> while rendering the map pushes the
/// stored depths back and fixes it (O toggles it). The map's texels show as jagged shadow edges: the
/// aliasing the book warns about (R cycles the map's size).
/// </summary>
public class ShadowMapping(bool polygonOffset = true, int mapSize = 0) : Game
{
    readonly ShadowStage stage = new();
    public bool PolygonOffset { get; private set; } = polygonOffset;
    /// <summary>0: the largest power of two that fits the window (512 at 800×600); else this size.</summary>
    public int RequestedMapSize { get; private set; } = mapSize;
    int depthTexture;
    float time;

    /// <summary>Wide enough for every caster; the floor under the light reaches outside the map, where the
    /// border (depth 1) compares as lit — right, since no caster is outside the light's view.</summary>
    public const float LightFieldOfView = 100.0f, LightNear = 1.0f, LightFar = 20.0f;
    public static Matrix4 LightView => Matrix4.LookAt(ShadowStage.FixedLight, new Vector3(0, 0, 0), Vector3.UnitY);
    public static Matrix4 LightProjection => Matrix4.Perspective(LightFieldOfView, 1.0f, LightNear, LightFar);

    int MapSize
    {
        get
        {
            int fits = 1;
            while (fits * 2 <= Math.Min(Width, Height) && fits < 512) fits *= 2;
            return RequestedMapSize == 0 ? fits : Math.Min(RequestedMapSize, fits);
        }
    }

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        ShadowStage.SetUpLighting();
        stage.Initialize();

        depthTexture = GL.GenTexture();
        GL.BindTexture(TextureTarget.Texture2D, depthTexture);
        // Nearest: each texel is a yes/no, and its square edges are the aliasing the book shows.
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.Nearest);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMagFilter, (int)TextureMagFilter.Nearest);
        // Outside the light's view the border is the farthest depth, 1: lit (GL 1.3 border clamp).
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapS, (int)TextureWrapMode.ClampToBorder);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapT, (int)TextureWrapMode.ClampToBorder);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureBorderColor, new[] { 1.0f, 1.0f, 1.0f, 1.0f });
        // ARB_shadow: compare the texture coordinate r with the stored depth instead of returning it.
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureCompareMode, (int)TextureCompareMode.CompareRToTexture);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureCompareFunc, (int)All.Lequal);
        // The 0/1 result goes to all four channels, so the alpha test can use it.
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.DepthTextureMode, (int)All.Intensity);
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.BindTexture(TextureTarget.Texture2D, depthTexture);
        GL.TexImage2D(TextureTarget.Texture2D, 0, PixelInternalFormat.DepthComponent24, MapSize, MapSize, 0,
            PixelFormat.DepthComponent, PixelType.UnsignedInt, IntPtr.Zero);
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    public override void Update(float dTime)
    {
        time += dTime;
        if (Input.KeyPressed(Key.O)) PolygonOffset = !PolygonOffset;
        if (Input.KeyPressed(Key.R))
        {
            RequestedMapSize = RequestedMapSize switch { 0 => 128, 128 => 64, _ => 0 };
            Resize(Width, Height);
        }
    }

    public override void Render()
    {
        Vector3 light = ShadowStage.FixedLight;
        int size = MapSize;

        // 1. Depth from the light, into the corner of the back buffer, then into the depth texture.
        GL.Viewport(0, 0, size, size);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(LightProjection.OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadMatrix(LightView.OpenGL);
        GL.ColorMask(false, false, false, false);
        GL.Disable(EnableCap.Lighting);
        if (PolygonOffset)
        {
            GL.Enable(EnableCap.PolygonOffsetFill);
            GL.PolygonOffset(2.0f, 4.0f); // 2 × the depth slope plus 4 steps of the depth buffer
        }
        stage.DrawFloor();
        stage.DrawCasters();
        GL.Disable(EnableCap.PolygonOffsetFill);
        GL.BindTexture(TextureTarget.Texture2D, depthTexture);
        GL.CopyTexSubImage2D(TextureTarget.Texture2D, 0, 0, 0, 0, 0, size, size);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.ColorMask(true, true, true, true);
        GL.Enable(EnableCap.Lighting);
        GL.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);

        // 2. From the camera, ambient only.
        GL.Viewport(0, 0, Width, Height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Matrix4.Perspective(ShadowStage.FieldOfView, (float)Width / Height, ShadowStage.Near, ShadowStage.Far).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
        var (eye, target) = ShadowStage.CameraAt(time);
        GL.LoadMatrix(ShadowStage.View(eye, target).OpenGL);
        ShadowStage.PlaceLight(light);
        GL.Disable(EnableCap.Light0);
        stage.DrawFloor();
        stage.DrawCasters();

        // 3. Lit, where the shadow map says the light reaches. The eye planes are the identity's rows, given
        // under the view matrix: GL stores them times the view's inverse, so s, t, r, q are world x, y, z, w.
        GL.Enable(EnableCap.Light0);
        SetEyeLinear(TextureCoordName.S, TextureGenParameter.EyePlane, [1, 0, 0, 0], EnableCap.TextureGenS);
        SetEyeLinear(TextureCoordName.T, TextureGenParameter.EyePlane, [0, 1, 0, 0], EnableCap.TextureGenT);
        SetEyeLinear(TextureCoordName.R, TextureGenParameter.EyePlane, [0, 0, 1, 0], EnableCap.TextureGenR);
        SetEyeLinear(TextureCoordName.Q, TextureGenParameter.EyePlane, [0, 0, 0, 1], EnableCap.TextureGenQ);
        // World → light clip space → 0..1 (x, y for the lookup, z = r for the comparison).
        Matrix4 bias = Matrix4.Translate(0.5f, 0.5f, 0.5f) * Matrix4.Scale(0.5f);
        GL.MatrixMode(MatrixMode.Texture);
        GL.LoadMatrix((bias * LightProjection * LightView).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.BindTexture(TextureTarget.Texture2D, depthTexture);
        GL.Enable(EnableCap.Texture2D);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Modulate);
        GL.Enable(EnableCap.AlphaTest);
        GL.AlphaFunc(AlphaFunction.Gequal, 0.99f);
        GL.DepthFunc(DepthFunction.Lequal);
        stage.DrawFloor();
        stage.DrawCasters();

        GL.DepthFunc(DepthFunction.Less);
        GL.Disable(EnableCap.AlphaTest);
        GL.Disable(EnableCap.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.MatrixMode(MatrixMode.Texture);
        GL.LoadIdentity();
        GL.MatrixMode(MatrixMode.Modelview);
        foreach (var cap in new[] { EnableCap.TextureGenS, EnableCap.TextureGenT, EnableCap.TextureGenR, EnableCap.TextureGenQ })
            GL.Disable(cap);
        ShadowStage.DrawLightMarker(light);
    }

    static void SetEyeLinear(TextureCoordName coord, TextureGenParameter plane, float[] equation, EnableCap cap)
    {
        GL.TexGen(coord, TextureGenParameter.TextureGenMode, (int)TextureGenMode.EyeLinear);
        GL.TexGen(coord, plane, equation);
        GL.Enable(cap);
    }

    public override void Shutdown()
    {
        GL.DeleteTexture(depthTexture);
        stage.Shutdown();
    }
}
