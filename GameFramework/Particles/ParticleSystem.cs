using Math_Implementation;

namespace GameFramework.Particles;

/// <summary>
/// Book 1.9.2.2: the base of every particle effect. It owns a pool of <c>maxParticles</c> particles made
/// up front; the live ones are always <c>particleList[0 .. numParticles-1]</c>. <see cref="Emit"/> brings
/// particles to life through the subclass's <see cref="InitParticle"/>; the subclass moves, kills and
/// draws them in <see cref="Update"/> and <see cref="Render"/>.
/// </summary>
public class ParticleSystem
{
    protected List<Particle> particleList;
    protected int maxParticles;
    protected int numParticles;
    protected Vector3 systemOrigin;
    protected float accumulatedTime;
    protected Random random;

    /// <param name="seed">Seeds the system's random numbers, so a run can be repeated exactly (the book's
    /// <c>new Random()</c> differs every run).</param>
    public ParticleSystem(int maxParticles, Vector3 origin, int seed = 1)
    {
        if (maxParticles < 0) throw new ArgumentOutOfRangeException(nameof(maxParticles), maxParticles, "a particle system cannot hold a negative number of particles");
        particleList = new List<Particle>(maxParticles);
        this.maxParticles = maxParticles;
        systemOrigin = new Vector3(origin.X, origin.Y, origin.Z);
        numParticles = 0;
        accumulatedTime = 0f;
        random = new Random(seed);
        for (int i = 0; i < maxParticles; ++i)
            particleList.Add(new Particle());
    }

    /// <summary>How many particles are alive.</summary>
    public int ParticleCount => numParticles;
    public int MaxParticles => maxParticles;
    public Vector3 Origin => systemOrigin;

    /// <summary>The live particles (read-only view for tests and tools).</summary>
    public IEnumerable<Particle> LiveParticles => particleList.Take(numParticles);

    public virtual void Update(float deltaTime) { }
    public virtual void Render() { }
    /// <summary>Frees what the constructor made (a texture, say).</summary>
    public virtual void Shutdown() { }

    /// <summary>Sets up a newly born particle; every subclass gives its own.</summary>
    public virtual void InitParticle(int index)
    {
        Console.WriteLine("ParticleSystem.InitParticle should never be called directly");
        Console.WriteLine("Only subclasses should call this function!");
    }

    /// <summary>Brings up to <paramref name="request"/> particles to life.</summary>
    /// <returns>How many could not be spawned because the pool was full (ideally 0).</returns>
    public int Emit(int request)
    {
        while (request > 0 && numParticles < maxParticles)
        {
            InitParticle(numParticles);
            numParticles++;
            request--;
        }
        return request;
    }
}
