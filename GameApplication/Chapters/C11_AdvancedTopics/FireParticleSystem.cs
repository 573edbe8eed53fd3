using GameFramework.Particles;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.13 Particles: fire on the book's <see cref="ParticleSystem"/>. Flames are born on a disc round the
/// origin, rise and spread, and live <see cref="MinLife"/> to <see cref="MaxLife"/> seconds; their colour goes
/// from yellow-white through orange and red to black as they age. Black adds nothing, so with additive
/// blending a flame fades out by itself and the flames need no sorting. Each is a camera-facing quad
/// (a spherical billboard). A few embers fly higher as point sprites.
/// </summary>
public class FireParticleSystem : ParticleSystem
{
    public const float FlamesPerSecond = 120f, MinLife = 0.6f, MaxLife = 1.2f, Radius = 0.45f;

    // The book's Particle has no age: keep ages and lifetimes beside the pool, slot for slot.
    readonly float[] age, life;

    public FireParticleSystem(int maxParticles, Vector3 origin, int seed = 1) : base(maxParticles, origin, seed)
    {
        age = new float[maxParticles];
        life = new float[maxParticles];
    }

    /// <summary>Whether new flames are born (off: the fire dies down).</summary>
    public bool Emitting { get; set; } = true;

    public float AgeOf(int i) => age[i];
    public float LifeOf(int i) => life[i];

    public override void InitParticle(int index)
    {
        Particle p = particleList[index];
        // Uniform on the disc: radius from the square root of a uniform number.
        float r = Radius * MathF.Sqrt((float)random.NextDouble()), a = (float)random.NextDouble() * 2f * MathF.PI;
        p.position = new Vector3(systemOrigin.X + r * MathF.Cos(a), systemOrigin.Y, systemOrigin.Z + r * MathF.Sin(a));
        // Rise at 1 to 1.8 units a second, drifting inwards a little so the flame comes to a point.
        p.velocity = new Vector3(-0.6f * r * MathF.Cos(a), 1f + 0.8f * (float)random.NextDouble(), -0.6f * r * MathF.Sin(a));
        p.size = 0.5f + 0.3f * (float)random.NextDouble();
        age[index] = 0f;
        life[index] = MinLife + (MaxLife - MinLife) * (float)random.NextDouble();
    }

    public override void Update(float deltaTime)
    {
        // The snow's kill loop: advance each live flame; a dead one swaps slots with the last live one (its age and
        // life come with it) and i stays.
        int i = 0;
        while (i < numParticles)
        {
            age[i] += deltaTime;
            particleList[i].position = particleList[i].position + particleList[i].velocity * deltaTime;
            if (age[i] >= life[i])
            {
                numParticles--;
                (particleList[i], particleList[numParticles]) = (particleList[numParticles], particleList[i]);
                age[i] = age[numParticles];
                life[i] = life[numParticles];
                continue;
            }
            i++;
        }
        if (!Emitting) return;
        accumulatedTime += deltaTime;
        int born = (int)(FlamesPerSecond * accumulatedTime);
        accumulatedTime -= born / FlamesPerSecond;
        Emit(born);
    }

    /// <summary>The flame colour at fraction <paramref name="t"/> (0 born .. 1 dead) of its life: white-yellow, orange, red, black.</summary>
    public static (float R, float G, float B) Colour(float t) =>
        (Math.Clamp(1.6f * (1f - t), 0f, 1f), Math.Clamp(1.1f * (1f - t) * (1f - t), 0f, 1f), Math.Clamp(0.5f * (1f - 2f * t), 0f, 1f));

    /// <summary>Draws the flames as billboards facing the camera of <paramref name="view"/>, with the bound texture.</summary>
    public void Render(Matrix4 view)
    {
        // The camera's right and up are the view matrix's first two rows: corners p ± right·s ± up·s face it.
        var m = view.Matrix;
        var right = new Vector3(m[0], m[1], m[2]);
        var up = new Vector3(m[4], m[5], m[6]);
        GL.Begin(PrimitiveType.Quads);
        for (int i = 0; i < numParticles; i++)
        {
            var (r, g, b) = Colour(age[i] / life[i]);
            GL.Color3(r, g, b);
            Vector3 p = particleList[i].position;
            float s = particleList[i].size * (1f - 0.5f * age[i] / life[i]) / 2f; // shrinking as it rises
            foreach (var (u, v) in new[] { (0f, 1f), (1f, 1f), (1f, 0f), (0f, 0f) })
            {
                Vector3 corner = p + right * ((2 * u - 1) * s) + up * ((1 - 2 * v) * s);
                GL.TexCoord2(u, v);
                GL.Vertex3(corner.X, corner.Y, corner.Z);
            }
        }
        GL.End();
    }
}
