using BenchmarkDotNet.Configs;
using BenchmarkDotNet.Diagnosers;
using BenchmarkDotNet.Jobs;
using BenchmarkDotNet.Running;
using BenchmarkDotNet.Toolchains.InProcess.Emit;
using GameHosting.Imaging;

namespace Benchmarks;

/// <summary>
/// The micro-benchmarks: `dotnet run -c Release --project Benchmarks` runs them all (arguments go to
/// BenchmarkDotNet, e.g. <c>--filter *ImageDiff*</c>). A short job — one process, 3 warm-up and 5 measured
/// iterations — run in this process (no generated project to build), so the whole suite takes minutes; the
/// machine is shared and noisy, so read the ratio columns against each table's baseline rather than the times.
/// <c>png</c> as the first argument runs the PNG encoder comparison instead (<see cref="PngEncoders"/>).
/// </summary>
public static class Program
{
    public static int Main(string[] args)
    {
        if (args.Length > 0 && args[0] == "png") return PngEncoders.Run(args[1..]);
        var job = Job.ShortRun.WithIterationCount(5).WithToolchain(InProcessEmitToolchain.Instance).WithId("Short");
        var config = DefaultConfig.Instance.AddJob(job).AddDiagnoser(MemoryDiagnoser.Default)
            .WithOptions(ConfigOptions.DisableLogFile);
        BenchmarkSwitcher.FromAssembly(typeof(Program).Assembly).Run(args.Length > 0 ? args : ["--filter", "*"], config);
        return 0;
    }
}
