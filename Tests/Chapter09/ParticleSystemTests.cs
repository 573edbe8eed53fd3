using GameFramework.Particles;
using Math_Implementation;

namespace Tests.Chapter09;

/// <summary>1.9.2.2: the base system's pool and Emit, without GL.</summary>
// A test here reads what a scene prints with Console.SetOut, which is the whole process's.
[NonParallelizable]
public class ParticleSystemTests
{
    sealed class Counting(int max) : ParticleSystem(max, new Vector3(1, 2, 3))
    {
        public readonly List<int> Initialised = [];
        public override void InitParticle(int index) => Initialised.Add(index);
        public int Count => numParticles;
        public int PoolSize => particleList.Count;
    }

    [Test]
    public void The_pool_is_made_up_front_and_starts_empty()
    {
        var system = new Counting(7);
        Assert.That(system.PoolSize, Is.EqualTo(7));
        Assert.That(system.Count, Is.Zero);
        Assert.That(system.Origin, Is.EqualTo(new Vector3(1, 2, 3)));
    }

    [Test]
    public void Emit_fills_the_next_slots_and_returns_what_did_not_fit()
    {
        var system = new Counting(5);
        Assert.That(system.Emit(3), Is.Zero);
        Assert.That(system.Emit(4), Is.EqualTo(2), "only 2 of 4 fit");
        Assert.That(system.Emit(1), Is.EqualTo(1), "full");
        Assert.That(system.Emit(0), Is.Zero);
        Assert.That(system.Initialised, Is.EqualTo(new[] { 0, 1, 2, 3, 4 }));
        Assert.That(system.Count, Is.EqualTo(5));
    }

    [Test]
    public void The_base_InitParticle_says_it_should_not_be_called()
    {
        var output = new StringWriter();
        var previous = Console.Out;
        Console.SetOut(output);
        try
        {
            new ParticleSystem(2, new Vector3()).Emit(1);
        }
        finally
        {
            Console.SetOut(previous);
        }
        Assert.That(output.ToString().Split(Environment.NewLine, StringSplitOptions.RemoveEmptyEntries), Is.EqualTo(new[]
        {
            "ParticleSystem.InitParticle should never be called directly",
            "Only subclasses should call this function!",
        }));
    }
}
