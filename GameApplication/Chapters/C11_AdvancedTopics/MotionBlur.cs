using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>How <see cref="MotionBlur"/> smears the moving ball.</summary>
public enum MotionBlurMode
{
    /// <summary>The accumulation buffer: the last N frames, each weighted 1/N.</summary>
    Accumulation,
    /// <summary>The cheap alternative: the previous frame drawn again at 80 %, the new one over it.</summary>
    PreviousFrame,
}

/// <summary>
/// 1.11.14 Motion Blur with the accumulation buffer. The scene is drawn at the times of the last N frames,
/// oldest first, <see cref="SubSteps"/> pictures a frame; <c>GL.Accum(Load, w)</c> takes the first picture,
/// <c>GL.Accum(Accum, w)</c> adds each next one (w = 1 / the number of pictures), and <c>GL.Accum(Return, 1)</c> writes the average back to the colour buffer. Whatever moves is
/// smeared along its path, whatever stands still (the head) stays sharp. N is 1 (no blur) or 3–8.
/// <para>The book says the GL spec guarantees "at least 3" frames: it does not. The accumulation buffer holds
/// one picture, of a precision the context has (OpenGL 1.x may give none at all; here 16 bits a channel), and
/// any number of frames can be added with weights that sum to 1 — the limit is the precision (8 frames of
/// 1/8 lose 3 bits), not a count.</para>
/// <para>The cheap alternative the book mentions: keep the last frame in a texture (<c>CopyTexSubImage2D</c>)
/// and draw it at 80 % opacity under the next one, so every older frame fades by 0.8 a frame. A frame here must
/// not depend on what was rendered before it (the offscreen host renders only the frames it keeps), so the
/// scene replays the last 16 frames through that loop; in a game it costs one copy and one quad a frame.</para>
/// </summary>
public class MotionBlur(int frames = 6, MotionBlurMode mode = MotionBlurMode.Accumulation) : Game
{
    public const float FrameTime = 1.0f / 60.0f;
    public const int TrailFrames = 16;
    /// <summary>Pictures accumulated per frame of exposure.</summary>
    public const int SubSteps = 4;
    public const float TrailOpacity = 0.8f;
    public static readonly Vector3 Eye = new(0, 4.0f, 6.0f), Target = new(0, 0.3f, 0);
    public static readonly (float R, float G, float B) BallColour = (1.0f, 0.9f, 0.2f);
    public const float BallRadius = 0.35f, OrbitRadius = 2.5f, TurnsPerSecond = 0.75f;

    public int Frames { get; private set; } = frames;
    public MotionBlurMode Mode { get; private set; } = mode;
    OBJModel head = null!;
    int previousFrame;
    int textureSize;
    float time = 1.0f; // start with a second of history, so frame 0 already has its trail

    public static Matrix4 View => Matrix4.LookAt(Eye, Target, Vector3.UnitY);

    /// <summary>The ball on its circle round the head at a time.</summary>
    public static Vector3 BallAt(float seconds)
    {
        float a = TurnsPerSecond * seconds * 2.0f * MathF.PI;
        return new Vector3(OrbitRadius * MathF.Sin(a), 0.4f, OrbitRadius * MathF.Cos(a));
    }

    /// <summary>The scene time of frame <paramref name="frame"/>.</summary>
    public static float SecondsAt(int frame) => 1.0f + frame * FrameTime;

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        // Lighting, as the shadow scenes light their stage: colour material, a dim global ambient and a white
        // diffuse light 0 (placed in Render, after the view).
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Enable(EnableCap.ColorMaterial);
        GL.ColorMaterial(MaterialFace.Front, ColorMaterialParameter.AmbientAndDiffuse);
        GL.LightModel(LightModelParameter.LightModelAmbient, new float[] { 0.3f, 0.3f, 0.3f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { 0.0f, 0.0f, 0.0f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new float[] { 0.8f, 0.8f, 0.8f, 1.0f });
        head = new OBJModel(Path.Combine(AppContext.BaseDirectory, AssetPaths.TestObject));
        previousFrame = GL.GenTexture();
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Matrix4.Perspective(60.0f, (float)width / height, 0.1f, 100.0f).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);

        // GL 1.x textures are powers of two: the frame goes into the corner of one big enough.
        for (textureSize = 1; textureSize < Math.Max(width, height); textureSize *= 2) { }
        GL.BindTexture(TextureTarget.Texture2D, previousFrame);
        GL.TexImage2D(TextureTarget.Texture2D, 0, PixelInternalFormat.Rgb8, textureSize, textureSize, 0, PixelFormat.Rgb, PixelType.UnsignedByte, IntPtr.Zero);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.Nearest);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMagFilter, (int)TextureMagFilter.Nearest);
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    public override void Update(float dTime)
    {
        time += dTime;
        for (int n = 3; n <= 8; n++)
            if (Input.KeyPressed(Key.Number0 + n)) { Frames = n; Mode = MotionBlurMode.Accumulation; }
        if (Input.KeyPressed(Key.Number1)) { Frames = 1; Mode = MotionBlurMode.Accumulation; }
        if (Input.KeyPressed(Key.T)) Mode = Mode == MotionBlurMode.PreviousFrame ? MotionBlurMode.Accumulation : MotionBlurMode.PreviousFrame;
    }

    public override void Render()
    {
        if (Mode == MotionBlurMode.PreviousFrame)
        {
            RenderPreviousFrameTrail();
            return;
        }
        if (Frames <= 1)
        {
            DrawScene(time);
            return;
        }
        // The ball moves 0.2 units a frame, so N pictures one frame apart show as N discs (strobing); SubSteps
        // pictures per frame, each at 1/(N·SubSteps), spread the same exposure into a smear.
        int pictures = Frames * SubSteps;
        for (int i = pictures - 1; i >= 0; i--)
        {
            GL.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
            DrawScene(time - i * FrameTime / SubSteps);
            // The first picture replaces what the buffer held; the others are added, each at 1/pictures.
            GL.Accum(i == pictures - 1 ? AccumOp.Load : AccumOp.Accum, 1.0f / pictures);
        }
        GL.Accum(AccumOp.Return, 1.0f);
    }

    void RenderPreviousFrameTrail()
    {
        for (int k = TrailFrames - 1; k >= 0; k--)
        {
            // The old frame first, faded to 80 % over the clear colour, then the new frame over it: the ball's
            // newest position is solid and its older ones fade behind it.
            GL.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
            if (k < TrailFrames - 1) DrawPreviousFrame();
            DrawScene(time - k * FrameTime);
            GL.BindTexture(TextureTarget.Texture2D, previousFrame);
            GL.CopyTexSubImage2D(TextureTarget.Texture2D, 0, 0, 0, 0, 0, Width, Height);
            GL.BindTexture(TextureTarget.Texture2D, 0);
        }
    }

    /// <summary>The last frame over the whole window at 80 % opacity.</summary>
    void DrawPreviousFrame()
    {
        GL.MatrixMode(MatrixMode.Projection);
        GL.PushMatrix();
        GL.LoadIdentity();
        GL.Ortho(0, 1, 0, 1, -1, 1);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.PushMatrix();
        GL.LoadIdentity();
        GL.Disable(EnableCap.DepthTest);
        GL.Disable(EnableCap.Lighting);
        GL.Enable(EnableCap.Texture2D);
        GL.Enable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
        GL.BindTexture(TextureTarget.Texture2D, previousFrame);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Modulate);
        GL.Color4(1.0f, 1.0f, 1.0f, TrailOpacity);
        float s = (float)Width / textureSize, t = (float)Height / textureSize;
        GL.Begin(PrimitiveType.Quads);
        GL.TexCoord2(0, 0); GL.Vertex2(0, 0);
        GL.TexCoord2(s, 0); GL.Vertex2(1, 0);
        GL.TexCoord2(s, t); GL.Vertex2(1, 1);
        GL.TexCoord2(0, t); GL.Vertex2(0, 1);
        GL.End();
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.Disable(EnableCap.Blend);
        GL.Disable(EnableCap.Texture2D);
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.DepthTest);
        GL.PopMatrix();
        GL.MatrixMode(MatrixMode.Projection);
        GL.PopMatrix();
        GL.MatrixMode(MatrixMode.Modelview);
    }

    /// <summary>The still head, lit, and the ball where it is at <paramref name="seconds"/>, unlit.</summary>
    void DrawScene(float seconds)
    {
        GL.LoadMatrix(View.OpenGL);
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 2.0f, 5.0f, 4.0f, 1.0f });
        GL.Color3(0.95f, 0.6f, 0.3f);
        head.Render(true, false);

        Vector3 ball = BallAt(seconds);
        GL.Disable(EnableCap.Lighting);
        GL.PushMatrix();
        GL.Translate(ball.X, ball.Y, ball.Z);
        GL.Scale(BallRadius, BallRadius, BallRadius);
        GL.Color3(BallColour.R, BallColour.G, BallColour.B);
        Primitives.DrawSphere(2);
        GL.PopMatrix();
        GL.Enable(EnableCap.Lighting);
    }

    public override void Shutdown()
    {
        GL.DeleteTexture(previousFrame);
        head.Destroy();
    }
}
