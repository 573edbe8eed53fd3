using GameFramework.Particles;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.13 Particles: rain on the book's <see cref="ParticleSystem"/>, like its snow but fast and drawn as
/// streaks: each drop is a line from where it is back along its velocity, the distance it falls in
/// <see cref="StreakSeconds"/> — what a camera's shutter would smear it into. Drops die at the ground.
/// </summary>
public class RainParticleSystem : ParticleSystem
{
    public const float DropsPerSecond = 600f, StreakSeconds = 0.04f;
    readonly Vector3 size;

    /// <param name="origin">The box's low corner; drops are born at its top and die at its bottom.</param>
    public RainParticleSystem(int maxParticles, Vector3 origin, Vector3 size, int seed = 2) : base(maxParticles, origin, seed)
    {
        this.size = size;
    }

    public override void InitParticle(int index)
    {
        Particle p = particleList[index];
        p.position = new Vector3(systemOrigin.X + (float)random.NextDouble() * size.X, systemOrigin.Y + size.Y,
            systemOrigin.Z + (float)random.NextDouble() * size.Z);
        p.velocity = new Vector3(0.8f, -9f - 3f * (float)random.NextDouble(), 0f); // a little wind along +X
    }

    public override void Update(float deltaTime)
    {
        // The snow's kill loop: move each live drop; one that reaches the ground swaps slots with the last live one.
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
        accumulatedTime += deltaTime;
        int born = (int)(DropsPerSecond * accumulatedTime);
        accumulatedTime -= born / DropsPerSecond;
        Emit(born);
    }

    public override void Render()
    {
        GL.Begin(PrimitiveType.Lines);
        for (int i = 0; i < numParticles; i++)
        {
            Vector3 head = particleList[i].position, tail = head - particleList[i].velocity * StreakSeconds;
            GL.Color4(0.7f, 0.75f, 0.9f, 0f); // the tail fades out
            GL.Vertex3(tail.X, tail.Y, tail.Z);
            GL.Color4(0.7f, 0.75f, 0.9f, 0.7f);
            GL.Vertex3(head.X, head.Y, head.Z);
        }
        GL.End();
    }
}
