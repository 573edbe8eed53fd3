using System.Diagnostics;
using System.Globalization;
using System.Reflection;
using GameApplication.Cli;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using GradingWorker;
using GameHosting.Native;
using GameHosting.Imaging;

namespace GameApplication.Grading;

/// <summary>One golden frame of an exercise: the student's render (none when it failed), the reference's, their diff.</summary>
public sealed record FrameComparison(int Frame, RgbaImage? Student, RgbaImage? Reference, DiffResult? Diff);

/// <summary>The verdict on one exercise.</summary>
/// <param name="Outcome">PASS, FAIL (a wrong picture, a rubric item, an OpenGL error), or why the picture could not be judged.</param>
/// <param name="Failure">Why the student's scene could not be compared (threw, GL error, timed out, missing); null when it rendered.</param>
/// <param name="Rubric">For an exercise judged by a rubric (<see cref="Grading.Rubric"/>): each item and whether the student's
/// frames have it; the verdict is then the rubric's, and the diff with the reference is only shown.</param>
public sealed record ExerciseResult(SceneInfo Exercise, string StudentName, Outcome Outcome, string? Failure, IReadOnlyList<FrameComparison> Frames,
    IReadOnlyList<RubricItem>? Rubric = null)
{
    public bool Passed => Outcome == Outcome.Pass;

    /// <summary>"rubric 3/4, failed: small (bound 71x54 px; …)", or null for an exercise judged exactly.</summary>
    public string? RubricSummary => Rubric == null || Failure != null ? null :
        $"rubric {Rubric.Count(i => i.Passed)}/{Rubric.Count}" +
        (Rubric.All(i => i.Passed) ? " items pass" : ", failed: " + string.Join("; ", Rubric.Where(i => !i.Passed).Select(i => $"{i.Name} ({i.Detail})")));

    /// <summary>Fraction of pixels, over all frames, within the channel tolerance; 0 when nothing was compared.</summary>
    public double MatchingFraction
    {
        get
        {
            var diffs = Frames.Where(f => f.Diff != null).Select(f => f.Diff!).ToList();
            long total = diffs.Sum(d => (long)d.TotalPixels);
            return total == 0 || Failure != null ? 0 : 1 - diffs.Sum(d => (long)d.DifferingPixels) / (double)total;
        }
    }

    /// <summary>"98.750%": three decimals, a point whatever the machine's locale.</summary>
    public static string Percent(double fraction) => (fraction * 100).ToString("0.000", CultureInfo.InvariantCulture) + "%";

    /// <summary>The largest channel difference over all frames (255 when nothing was compared).</summary>
    public int WorstDelta => Failure != null || Frames.All(f => f.Diff == null) ? 255 : Frames.Where(f => f.Diff != null).Max(f => f.Diff!.WorstDelta);

    /// <summary>"98.750% matching, worst delta 255 at (120,40) in frame 30", or the failure.</summary>
    public string Describe()
    {
        if (Failure != null) return Failure;
        if (RubricSummary != null) return RubricSummary;
        var worst = Frames.Where(f => f.Diff != null).MaxBy(f => f.Diff!.WorstDelta)!;
        string where = worst.Diff!.WorstDelta == 0 ? "" : $" at ({worst.Diff.WorstX},{worst.Diff.WorstY}) in frame {worst.Frame}";
        string sizes = Frames.Select(f => f.Diff!.SizeMismatch).FirstOrDefault(s => s != null) is { } mismatch ? $"; {mismatch}" : "";
        return $"{Percent(MatchingFraction)} matching, worst delta {WorstDelta}{where}{sizes}";
    }
}

/// <summary>
/// Judges a student's frames of an exercise against a fresh render of the reference at the same golden frames,
/// with the reference's input script (never against files on disk, which may be stale). The student's frames come
/// from a process of their own (<see cref="StudentProcesses"/>); the reference, our own code, renders here on a
/// thread of its own with its own OSMesa context.
/// </summary>
public static class ExerciseChecker
{
    public const int Width = 800, Height = 600;

    /// <summary>The verdict on a student's frames held against the reference's (both rendered at the exercise's golden frames).</summary>
    /// <param name="frames">The frames judged: the exercise's golden frames (the default, what <c>check</c> judges); the
    /// window's live verdict passes the one on screen for an exercise judged exactly (a rubric reads the golden frames).</param>
    public static ExerciseResult Judge(SceneInfo exercise, string studentName, RenderOutcome reference, RenderOutcome student,
        int channelTolerance = ImageDiff.DefaultChannelTolerance, double maxFraction = ImageDiff.DefaultMaxFraction, int[]? frames = null)
    {
        frames ??= exercise.GoldenFrames.Distinct().Order().ToArray();
        if (reference.Failure != null)
            return new(exercise, studentName, Outcome.Fail, $"the reference scene itself failed: {reference.Failure}", []);
        if (student.Failure != null || student.Images == null)
            return new(exercise, studentName, student.Kind, student.Failure ?? "no frames", Frames(frames, reference.Images, null));

        var compared = Frames(frames, reference.Images, student.Images)
            .Select(f => f with { Diff = ImageDiff.Compare(f.Reference!, f.Student!, channelTolerance) }).ToList();
        // An open-ended exercise is judged by its rubric on the student's frames alone; the diff is shown beside it.
        if (Rubric.For(exercise.Id) is { } rubric)
        {
            var items = rubric(student.Images);
            return new(exercise, studentName, items.All(i => i.Passed) ? Outcome.Pass : Outcome.Fail, null, compared, items);
        }
        bool passed = compared.All(f => ImageDiff.Passes(f.Diff!, maxFraction));
        return new(exercise, studentName, passed ? Outcome.Pass : Outcome.Fail, null, compared);
    }

    static List<FrameComparison> Frames(int[] frames, IReadOnlyList<(int Frame, RgbaImage Image)>? reference, IReadOnlyList<(int Frame, RgbaImage Image)>? student) =>
        frames.Select(n => new FrameComparison(n,
            student?.First(s => s.Frame == n).Image, reference?.First(r => r.Frame == n).Image, null)).ToList();

    /// <summary>The frames, or why there are none.</summary>
    /// <param name="Kind">What a failure counts as: <see cref="Outcome.Crashed"/> (threw, died), <see cref="Outcome.TimedOut"/>,
    /// <see cref="Outcome.NotSubmitted"/> (no class for the exercise), <see cref="Outcome.UnchangedStarter"/> (the class is the
    /// untouched starter) or <see cref="Outcome.Fail"/> (an OpenGL error: the scene ran, wrongly). Ignored when there are frames.</param>
    public sealed record RenderOutcome(IReadOnlyList<(int Frame, RgbaImage Image)>? Images, string? Failure, Outcome Kind = Outcome.Crashed);

    /// <summary>
    /// Renders one of our own scenes (a reference, a gallery card) on a new background thread (an OSMesa context is
    /// current on one thread only, so the thread makes its own) and waits at most <paramref name="timeout"/>. A
    /// thread that does not finish is left behind; being a background thread, it does not keep the process alive.
    /// A student's code never runs here: it could not be stopped (see <see cref="StudentProcesses"/>).
    /// </summary>
    /// <exception cref="DllNotFoundException">The machine cannot render at all (no libOSMesa): no exercise can be checked.</exception>
    public static RenderOutcome RenderOnOwnThread(Func<Game> create, int[] frames, InputScript? script, TimeSpan timeout)
    {
        IReadOnlyList<(int, RgbaImage)>? images = null;
        Exception? error = null;
        var thread = new Thread(() =>
        {
            try { images = OffscreenHost.Render(create, frames, Width, Height, script); }
            catch (Exception e) { error = e; } // handed to the checking thread below
        }) { IsBackground = true, Name = "scene render" };
        thread.Start();
        if (!thread.Join(timeout))
            return new(null, $"timed out: no result after {timeout.TotalSeconds.ToString("0.###", CultureInfo.InvariantCulture)} s (a loop that never ends in Initialize, Update or Render?)", Outcome.TimedOut);
        // No libOSMesa or no context: the machine cannot render at all, so no exercise can be checked.
        if (error is DllNotFoundException or EntryPointNotFoundException or OffscreenUnavailableException) throw error;
        return error == null ? new(images, null) : new(null, Failures.Explain(error, null), Failures.IsGLError(error) ? Outcome.Fail : Outcome.Crashed);
    }
}
