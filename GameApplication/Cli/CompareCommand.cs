using System.CommandLine;
using GameFramework.Imaging;
using GameHosting.Imaging;

namespace GameApplication.Cli;

/// <summary>
/// `compare ACTUAL EXPECTED [--exact]`: two PNGs, or every PNG under a folder against the same path under
/// another (a `render --out` folder against Tests/Goldens), with the golden tests' comparer and tolerance
/// (<see cref="ImageDiff"/>), or pixel for pixel with `--exact`. Exit 0 when all pass, 1 when any differs.
/// It is how CI holds the Windows build's frames, rendered under Wine, to the Linux goldens.
/// </summary>
public static class CompareCommand
{
    public static Command Build()
    {
        var actual = new Argument<string>("actual") { Description = "A PNG, or a folder of PNGs (e.g. renders/)." };
        var expected = new Argument<string>("expected") { Description = "The PNG or folder to compare with (e.g. Tests/Goldens)." };
        var exact = new Option<bool>("--exact") { Description = "Every channel of every pixel equal (default: the golden tolerance)." };
        var command = new Command("compare", "Compare PNGs with the golden tests' comparer: one line per image, exit 1 if any differs.") { actual, expected, exact };
        command.SetAction(r => Run(r.GetValue(actual)!, r.GetValue(expected)!, r.GetValue(exact), r.InvocationConfiguration.Output));
        return command;
    }

    /// <exception cref="UserError">A path is missing, or a folder holds no PNG or one with no counterpart.</exception>
    static int Run(string actual, string expected, bool exact, TextWriter stdout)
    {
        var pairs = Pairs(actual, expected);
        int tolerance = exact ? 0 : ImageDiff.DefaultChannelTolerance;
        double maxFraction = exact ? 0 : ImageDiff.DefaultMaxFraction;
        int failed = 0;
        foreach (var (name, a, e) in pairs)
        {
            var result = ImageDiff.Compare(Png.Read(e), Png.Read(a), tolerance);
            bool passes = ImageDiff.Passes(result, maxFraction) && (!exact || result.DifferingPixels == 0);
            if (!passes) failed++;
            stdout.WriteLine($"{(passes ? "equal " : "DIFFER")} {name}: {result.Describe()}");
        }
        string rule = exact ? "exact: every channel equal" : $"golden tolerance: channel delta {ImageDiff.DefaultChannelTolerance}, at most {ImageDiff.DefaultMaxFraction:P1} of pixels";
        stdout.WriteLine($"{pairs.Count - failed} of {pairs.Count} images pass ({rule})");
        return failed == 0 ? ExitCodes.Success : ExitCodes.Failure;
    }

    static List<(string Name, string Actual, string Expected)> Pairs(string actual, string expected)
    {
        if (File.Exists(actual))
            return File.Exists(expected) ? [(Path.GetFileName(actual), actual, expected)] : throw new UserError($"{expected}: no such file");
        if (!Directory.Exists(actual)) throw new UserError($"{actual}: no such file or folder");
        if (!Directory.Exists(expected)) throw new UserError($"{expected}: no such folder");
        var pairs = new List<(string, string, string)>();
        foreach (var file in Directory.EnumerateFiles(actual, "*.png", SearchOption.AllDirectories).Order(StringComparer.Ordinal))
        {
            string relative = Path.GetRelativePath(actual, file);
            string counterpart = Path.Combine(expected, relative);
            if (!File.Exists(counterpart)) throw new UserError($"{counterpart}: no such file (the counterpart of {file})");
            pairs.Add((relative.Replace('\\', '/'), file, counterpart));
        }
        return pairs.Count > 0 ? pairs : throw new UserError($"{actual}: no PNG in the folder");
    }
}
