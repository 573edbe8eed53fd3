using GameFramework;
using GameFramework.Particles;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C09_Particles;

/// <summary>
/// Book 1.9.2.3: snow falling through the box <c>origin + [0,width] x [0,height] x [0,depth]</c>. Flakes are
/// born at the top at 500 a second, fall at 1.5 to 2 units a second with a little drift, and die at the
/// bottom; each is a textured quad of side 0.25 to 0.5 facing -Z.
/// </summary>
public class SnowstormParticleSystem : ParticleSystem
{
    // The book's "public static" defaults and ranges. They are constants: a writable static would let one
    // scene's change leak into every other snowstorm (and into the next test).
    public static readonly Vector3 SNOWFLAKE_VELOCITY = new Vector3(0f, -2f, 0f);
    public static readonly Vector3 VELOCITY_VARIATION = new Vector3(0.2f, 0.5f, 0.2f);
    public const float SNOWFLAKE_SIZE = 0.25f;
    public const float SIZE_DELTA = 0.25f;
    public const float SNOWFLAKE_PER_SEC = 500;

    protected float height;
    protected float width;
    protected float depth;
    protected int texture = -1;

    /// <summary>Makes the pool and loads <c>Assets/snow.png</c> through the <see cref="TextureManager"/>,
    /// which the owner has initialised.</summary>
    public SnowstormParticleSystem(int maxParticles, Vector3 origin, Vector3 size, int seed = 1) : base(maxParticles, origin, seed)
    {
        height = size.Y;
        width = size.X;
        depth = size.Z;
        // Linear min and mag filters, no mipmaps, as the book sets them.
        texture = TextureManager.Instance.LoadTexture("Assets/snow.png");
    }

    public override void Shutdown()
    {
        if (texture >= 0) TextureManager.Instance.UnloadTexture(texture);
        texture = -1;
    }

    public override void Update(float deltaTime)
    {
        // Move every live particle; one that reaches the bottom dies: it swaps slots with the last live particle
        // (not yet moved this update, so i stays), and its object waits past the live ones for Emit to reuse it
        // (InitParticle sets every field), so a death allocates nothing. The rain and the fire of 1.11 kill the same way.
        int i = 0;
        while (i < numParticles)
        {
            particleList[i].position = particleList[i].position + particleList[i].velocity * deltaTime;
            if (particleList[i].position.Y <= systemOrigin.Y)
            {
                numParticles--;
                (particleList[i], particleList[numParticles]) = (particleList[numParticles], particleList[i]);
                continue;
            }
            i++;
        }

        // Emit whole particles for the time that has built up; keep the remainder for next time.
        accumulatedTime += deltaTime;
        int newParticles = (int)(SNOWFLAKE_PER_SEC * accumulatedTime);
        accumulatedTime -= 1.0f / SNOWFLAKE_PER_SEC * newParticles;
        Emit(newParticles);
    }

    public override void Render()
    {
        // Texturing, blending and white are what the flakes need; the book relied on the scene having
        // them set. Depth writes go off so that a flake's transparent corners cannot hide flakes behind
        // it (the flakes are not sorted); the world still hides the flakes behind it.
        GL.PushAttrib(AttribMask.EnableBit | AttribMask.ColorBufferBit | AttribMask.DepthBufferBit | AttribMask.CurrentBit);
        GL.Enable(EnableCap.Texture2D);
        GL.Enable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
        GL.DepthMask(false);
        GL.Color3(1f, 1f, 1f);

        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(texture));
        GL.Begin(PrimitiveType.Quads);
        for (int i = 0; i < numParticles; ++i)
        {
            Vector3 p = particleList[i].position;
            float s = particleList[i].size;
            // Top-left corner at the particle's position, in the XY plane: counter-clockwise seen from -Z.
            GL.TexCoord2(0, 1); GL.Vertex3(p.X, p.Y, p.Z);
            GL.TexCoord2(1, 1); GL.Vertex3(p.X + s, p.Y, p.Z);
            GL.TexCoord2(1, 0); GL.Vertex3(p.X + s, p.Y - s, p.Z);
            GL.TexCoord2(0, 0); GL.Vertex3(p.X, p.Y - s, p.Z);
        }
        GL.End();
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.PopAttrib();
    }

    public override void InitParticle(int index)
    {
        Particle particle = particleList[index];
        // Born anywhere on the top of the box (the book writes Y = height, which is the same for origin 0).
        particle.position.X = systemOrigin.X + (float)random.NextDouble() * width;
        particle.position.Y = systemOrigin.Y + height;
        particle.position.Z = systemOrigin.Z + (float)random.NextDouble() * depth;
        particle.size = SNOWFLAKE_SIZE + (float)random.NextDouble() * SIZE_DELTA;
        particle.velocity.X = SNOWFLAKE_VELOCITY.X + (float)random.NextDouble() * VELOCITY_VARIATION.X;
        particle.velocity.Y = SNOWFLAKE_VELOCITY.Y + (float)random.NextDouble() * VELOCITY_VARIATION.Y;
        particle.velocity.Z = SNOWFLAKE_VELOCITY.Z + (float)random.NextDouble() * VELOCITY_VARIATION.Z;
    }
}
