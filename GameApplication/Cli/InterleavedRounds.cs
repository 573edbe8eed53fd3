namespace GameApplication.Cli;

/// <summary>
/// Rates of several ways of doing one job, measured so that neither the order nor the machine's warming up
/// decides the result. A fresh process on this kind of machine speeds up for seconds (CPU clocks, llvmpipe's
/// code and buffers, the JIT's tiers), so measuring each way once, one after the other, compares warm-up stages.
/// Here every way first runs in rounds until its rate is stable, then in interleaved rounds (A B C A B C …):
/// each cell is the median over the rounds, its spread the half range, and a ratio between two ways is the
/// median of their ratios within each round (neighbours in time see the same machine).
/// </summary>
public sealed class InterleavedRounds
{
    /// <summary>One way to measure: <c>Step</c> does one unit of work (a frame); the rate is units per second.</summary>
    public sealed record Cell(string Name, Action Step);

    /// <param name="FirstRate">The cell's rate in the first warm-up round: how a single cold measurement would have seen it.</param>
    public sealed record Result(string Name, double[] Rates, double FirstRate = double.NaN)
    {
        public double Median => InterleavedRounds.Median(Rates);
        /// <summary>Half the range of the rounds' rates, relative to the median.</summary>
        public double Spread => Rates.Length == 0 ? 0 : (Rates.Max() - Rates.Min()) / 2 / Median;
    }

    /// <summary>Seconds since some fixed start; a real clock in `bench`, a simulated one in the tests.</summary>
    readonly Func<double> clock;

    public double SecondsPerSample { get; init; } = 0.25;
    public int MinStepsPerSample { get; init; } = 2;
    public int Rounds { get; init; } = 5;
    /// <summary>Warm-up ends when no cell's rate moved by more than this fraction from the previous warm-up round.</summary>
    public double StableWithin { get; init; } = 0.10;
    public int MinWarmupRounds { get; init; } = 2;
    public int MaxWarmupRounds { get; init; } = 10;

    /// <summary>How many warm-up rounds the last <see cref="Measure"/> took, and whether they ended stable.</summary>
    public int WarmupRounds { get; private set; }
    public bool WarmupStable { get; private set; }

    public InterleavedRounds(Func<double> clock) => this.clock = clock;

    /// <summary>Measures <paramref name="cells"/> in the given order in every round.</summary>
    public IReadOnlyList<Result> Measure(IReadOnlyList<Cell> cells)
    {
        var first = cells.Select(c => Sample(c)).ToArray();
        var previous = first;
        WarmupRounds = 1;
        WarmupStable = false;
        while (WarmupRounds < MaxWarmupRounds)
        {
            var rates = cells.Select(c => Sample(c)).ToArray();
            WarmupRounds++;
            bool stable = rates.Zip(previous).All(p => Math.Abs(p.First - p.Second) <= StableWithin * p.Second);
            previous = rates;
            if (stable && WarmupRounds >= MinWarmupRounds) { WarmupStable = true; break; }
        }
        var samples = cells.Select(_ => new double[Rounds]).ToArray();
        for (int round = 0; round < Rounds; round++)
            for (int c = 0; c < cells.Count; c++)
                samples[c][round] = Sample(cells[c]);
        return cells.Select((c, i) => new Result(c.Name, samples[i], first[i])).ToList();
    }

    double Sample(Cell cell)
    {
        double start = clock(), now;
        int steps = 0;
        do
        {
            cell.Step();
            steps++;
            now = clock();
        } while (steps < MinStepsPerSample || now - start < SecondsPerSample);
        return steps / (now - start);
    }

    /// <summary>The median over the rounds of <paramref name="numerator"/>'s rate over <paramref name="denominator"/>'s.</summary>
    public static double Ratio(Result numerator, Result denominator) =>
        Median(numerator.Rates.Zip(denominator.Rates, (n, d) => n / d).ToArray());

    public static double Median(double[] values)
    {
        if (values.Length == 0) return double.NaN;
        var sorted = values.Order().ToArray();
        int mid = sorted.Length / 2;
        return sorted.Length % 2 == 1 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
    }
}
