using GameApplication.Cli;

namespace Tests.Chapter10;

/// <summary>
/// The measuring scheme of `bench`, on a simulated machine so that nothing here depends on this machine's load:
/// frames of three methods cost 1/100, 1/200 and 1/500 s on a warm machine, a fresh machine is 5× slower and warms
/// up over seconds (as llvmpipe on the development machine does, see docs/benchmarks.md), and every frame's cost
/// has ±10 % seeded noise. Reversing the order of the methods must give the same medians within their spread and
/// the same ratios, and a naive one-pass measurement on the same machine must not (so the machine is hard enough).
/// </summary>
public class InterleavedRoundsTests
{
    static readonly double[] WarmCost = [1 / 100.0, 1 / 200.0, 1 / 500.0];

    sealed class SimulatedMachine(int seed)
    {
        readonly Random noise = new(seed);
        public double Now { get; private set; }
        public void Frame(int method) =>
            Now += WarmCost[method] * (1 + 4 * Math.Exp(-Now / 1.5)) * (1 + 0.1 * (2 * noise.NextDouble() - 1));
    }

    static Dictionary<int, InterleavedRounds.Result> Measure(int[] order, int seed)
    {
        var machine = new SimulatedMachine(seed);
        var measurer = new InterleavedRounds(() => machine.Now) { SecondsPerSample = 0.25, Rounds = 5 };
        var results = measurer.Measure(order.Select(m => new InterleavedRounds.Cell($"m{m}", () => machine.Frame(m))).ToList());
        Assert.That(measurer.WarmupStable, Is.True, "the warm-up ends on a stable rate");
        return order.Select((m, i) => (m, results[i])).ToDictionary(p => p.m, p => p.Item2);
    }

    [TestCase(1)]
    [TestCase(2)]
    [TestCase(3)]
    public void Reversing_the_order_gives_the_same_medians_within_the_spread(int seed)
    {
        var forward = Measure([0, 1, 2], seed);
        var reverse = Measure([2, 1, 0], seed + 100);
        Assert.Multiple(() =>
        {
            for (int m = 0; m < 3; m++)
            {
                var (f, r) = (forward[m], reverse[m]);
                double allowed = Math.Max(f.Spread * f.Median, r.Spread * r.Median);
                Assert.That(Math.Abs(f.Median - r.Median), Is.LessThanOrEqualTo(allowed), $"method {m}: {f.Median:0.0} vs {r.Median:0.0} fps");
            }
            // Ratios within a round cancel the warm-up still left: they are the true ones.
            Assert.That(InterleavedRounds.Ratio(forward[2], forward[0]), Is.EqualTo(5).Within(10).Percent);
            Assert.That(InterleavedRounds.Ratio(reverse[2], reverse[0]), Is.EqualTo(5).Within(10).Percent);
            Assert.That(InterleavedRounds.Ratio(forward[1], forward[0]), Is.EqualTo(2).Within(10).Percent);
            Assert.That(InterleavedRounds.Ratio(reverse[1], reverse[0]), Is.EqualTo(2).Within(10).Percent);
        });
    }

    [Test]
    public void The_simulated_machine_fools_a_single_pass_in_fixed_order()
    {
        // The old `bench`: one warm-up frame, then each method once for 1 s, in table order.
        var machine = new SimulatedMachine(1);
        var rates = new double[3];
        for (int m = 0; m < 3; m++)
        {
            machine.Frame(m);
            double start = machine.Now;
            int frames = 0;
            while (machine.Now - start < 1) { machine.Frame(m); frames++; }
            rates[m] = frames / (machine.Now - start);
        }
        Assert.That(rates[2] / rates[0], Is.GreaterThan(5 * 1.5), "the first method measured cold looks far slower than it is");
    }

    [Test]
    public void Medians_and_spreads()
    {
        var r = new InterleavedRounds.Result("x", [10, 30, 20, 12, 18]);
        Assert.Multiple(() =>
        {
            Assert.That(r.Median, Is.EqualTo(18));
            Assert.That(r.Spread, Is.EqualTo((30 - 10) / 2.0 / 18).Within(1e-12));
            Assert.That(InterleavedRounds.Median([4, 1, 3, 2]), Is.EqualTo(2.5));
            Assert.That(InterleavedRounds.Ratio(new("a", [2, 8, 3]), new("b", [1, 2, 3])), Is.EqualTo(2), "median of per-round ratios 2, 4, 1");
        });
    }
}
