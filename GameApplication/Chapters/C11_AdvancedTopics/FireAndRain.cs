using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.13 Particles: a camp fire in the rain at dusk, two systems on the book's <c>ParticleSystem</c>.
/// <list type="bullet">
/// <item>Fire (<see cref="FireParticleSystem"/>): billboarded quads with the soft <c>fire.png</c> glow, blended
/// with <c>BlendFunc(One, One)</c> — additive: overlapping flames add up towards white, they never darken
/// what is behind, so they need no sorting; depth writes off, the depth test on.</item>
/// <item>Embers: the same glow as <b>point sprites</b> (GL 2.0 / ARB_point_sprite): one vertex each, GL makes
/// the square and its texture coordinates (<c>CoordReplace</c>) — cheaper than a quad when a fixed pixel size
/// will do.</item>
/// <item>Rain (<see cref="RainParticleSystem"/>): streaks as lines, alpha-blended <c>SrcAlpha, One</c>.</item>
/// </list>
/// </summary>
public sealed class FireAndRain(bool fire = true, bool rain = true) : Game
{
    FireParticleSystem flames = null!, embers = null!;
    RainParticleSystem drops = null!;
    int glow = -1;
    float seconds;

    public FireParticleSystem Flames => flames;

    public static Matrix4 View(float seconds)
    {
        float a = (80f + 6f * seconds) * MathF.PI / 180f;
        return Matrix4.LookAt(new Vector3(6f * MathF.Cos(a), 2.5f, 6f * MathF.Sin(a)), new Vector3(0f, 1f, 0f), new Vector3(0f, 1f, 0f));
    }

    public static Matrix4 Projection(int width, int height) => Matrix4.Perspective(60f, width / (float)height, 0.2f, 100f);

    public override void Initialize()
    {
        TextureManager.Instance.Initialize();
        glow = TextureManager.Instance.LoadTexture("Assets/fire.png");
        flames = new FireParticleSystem(400, new Vector3(0f, 0f, 0f), seed: 3);
        embers = new FireParticleSystem(60, new Vector3(0f, 0.2f, 0f), seed: 4);
        drops = new RainParticleSystem(2000, new Vector3(-6f, 0f, -6f), new Vector3(12f, 8f, 12f));
        GL.Enable(EnableCap.DepthTest);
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
        if (fire)
        {
            flames.Update(dTime);
            embers.Update(dTime * 0.35f); // embers: the same system slowed down, so they live longer and fly higher
        }
        if (rain) drops.Update(dTime);
    }

    public override void Render()
    {
        // Dusk: a dark sky instead of the host's CadetBlue (the host sets its clear colour every frame).
        GL.ClearColor(0.05f, 0.07f, 0.14f, 1f);
        GL.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
        var view = View(seconds);
        GL.LoadMatrix(view.OpenGL);

        // The ground and a ring of stones round the fire.
        GL.Color3(0.12f, 0.14f, 0.1f);
        GL.Begin(PrimitiveType.Quads);
        GL.Vertex3(-8f, 0f, -8f); GL.Vertex3(-8f, 0f, 8f); GL.Vertex3(8f, 0f, 8f); GL.Vertex3(8f, 0f, -8f);
        GL.End();
        GL.Color3(0.3f, 0.28f, 0.26f);
        for (int i = 0; i < 10; i++)
        {
            float a = i * MathF.PI / 5f;
            GL.PushMatrix();
            GL.Translate(0.75f * MathF.Cos(a), 0.08f, 0.75f * MathF.Sin(a));
            GL.Scale(0.14f, 0.1f, 0.14f);
            Primitives.Cube();
            GL.PopMatrix();
        }

        GL.Enable(EnableCap.Blend);
        GL.DepthMask(false); // blended particles: tested against the world, not against each other
        if (rain)
        {
            GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.One);
            drops.Render();
        }
        if (fire)
        {
            GL.Enable(EnableCap.Texture2D);
            GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(glow));
            GL.BlendFunc(BlendingFactorSrc.One, BlendingFactorDest.One); // add: the glow's black rim adds nothing
            flames.Render(view);

            GL.Enable(EnableCap.PointSprite);
            GL.TexEnv(TextureEnvTarget.PointSprite, TextureEnvParameter.CoordReplace, 1);
            GL.PointSize(5f);
            GL.Begin(PrimitiveType.Points);
            foreach (var ember in embers.LiveParticles)
            {
                GL.Color3(1f, 0.6f, 0.2f);
                GL.Vertex3(ember.position.X, ember.position.Y, ember.position.Z);
            }
            GL.End();
            GL.PointSize(1f);
            GL.TexEnv(TextureEnvTarget.PointSprite, TextureEnvParameter.CoordReplace, 0);
            GL.Disable(EnableCap.PointSprite);
            GL.BindTexture(TextureTarget.Texture2D, 0);
            GL.Disable(EnableCap.Texture2D);
        }
        GL.DepthMask(true);
        GL.Disable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.One, BlendingFactorDest.Zero); // GL's default
        GL.Color3(1f, 1f, 1f);
    }

    public override void Shutdown()
    {
        TextureManager.Instance.UnloadTexture(glow);
        TextureManager.Instance.Shutdown();
        GL.Disable(EnableCap.DepthTest);
    }
}
