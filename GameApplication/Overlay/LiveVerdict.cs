using GameApplication.Grading;
using GameFramework;
using GameFramework.Imaging;
using GameHosting.Imaging;

namespace GameApplication.Overlay;

/// <summary>One line of the live verdict; <paramref name="Passed"/> is null for a line that only informs.</summary>
public sealed record VerdictLine(string Text, bool? Passed);

/// <summary>
/// The comparison view's verdict on the frame on screen, judged by the checker itself (<see cref="ExerciseChecker.Judge"/>,
/// the one way an exercise is judged): for an exercise judged exactly, the frame's matching pixels and PASS or FAIL
/// by the checker's bound; for one judged by a rubric, each item PASS or FAIL, judged on the golden frames the rubric
/// reads, as the window rendered them (the frame on screen is one of them at a golden frame; F9 goes to the next).
/// Scenes are deterministic, so a golden frame rendered once stays what it is over replays and restarts.
/// </summary>
public sealed class LiveVerdict(SceneInfo exercise, string studentName)
{
    readonly int[] goldens = exercise.GoldenFrames.Distinct().Order().ToArray();
    readonly Dictionary<int, (RgbaImage Student, RgbaImage Reference)> seen = [];
    int? judged;

    /// <summary>What the overlay shows under the status line.</summary>
    public IReadOnlyList<VerdictLine> Lines { get; private set; } = [];

    /// <summary>The checker's verdict behind <see cref="Lines"/>: on the frame on screen, or on the golden frames for a rubric; null before all of them were seen.</summary>
    public ExerciseResult? Result { get; private set; }

    bool ByRubric => Rubric.For(exercise.Id) != null;

    /// <summary>Frames between two verdicts of a running scene: judging an 800x600 frame takes as long as some three frames
    /// at 60 Hz, so a running scene is judged six times a second; a paused one at every step, and every golden frame.</summary>
    public const int RunningEvery = 10;

    /// <summary>Judges frame <paramref name="frame"/> as rendered by the student's scene and the reference (once per frame number;
    /// while <paramref name="running"/>, every <see cref="RunningEvery"/> frames and at golden frames).</summary>
    public void Judge(int frame, RgbaImage student, RgbaImage reference, bool running = false)
    {
        bool golden = goldens.Contains(frame);
        if (golden) seen[frame] = (student, reference);
        if (judged == frame) return;
        if (running && !golden && judged is int last && frame > last && frame - last < RunningEvery) return;
        judged = frame;
        if (!ByRubric)
        {
            var now = ExerciseChecker.Judge(exercise, studentName, new([(frame, reference)], null), new([(frame, student)], null), frames: [frame]);
            Result = now;
            string match = $"frame {frame}: {ExerciseResult.Percent(now.MatchingFraction)} of pixels match the reference";
            string bound = ExerciseResult.Percent(1 - ImageDiff.DefaultMaxFraction);
            Lines = [new($"{(now.Passed ? "PASS" : "FAIL")}  {match} (the check needs {bound})", now.Passed)];
            return;
        }
        var lines = new List<VerdictLine>();
        var missing = goldens.Where(g => !seen.ContainsKey(g)).ToArray();
        if (missing.Length > 0)
        {
            Result = null;
            lines.Add(new($"rubric judged at frames {string.Join(", ", goldens)}: frame {string.Join(", ", missing)} not shown yet (F9 goes there)", null));
        }
        else
        {
            Result = ExerciseChecker.Judge(exercise, studentName,
                new([.. goldens.Select(g => (g, seen[g].Reference))], null), new([.. goldens.Select(g => (g, seen[g].Student))], null));
            lines.Add(new($"{(Result.Passed ? "PASS" : "FAIL")}  rubric at frames {string.Join(", ", goldens)}: {Result.Rubric!.Count(i => i.Passed)}/{Result.Rubric!.Count} items", Result.Passed));
            lines.AddRange(Result.Rubric!.Select(i => new VerdictLine($"- {(i.Passed ? "PASS" : "FAIL")}  {i.Name}: {i.Detail}", i.Passed)));
        }
        // The diff the checker shows beside a rubric's verdict (the checker's own comparison, its tolerance).
        var diff = ImageDiff.Compare(reference, student, ImageDiff.DefaultChannelTolerance);
        lines.Add(new($"frame {frame}: {ExerciseResult.Percent(1 - diff.Fraction)} of pixels match the reference (shown only: the rubric judges)", null));
        Lines = lines;
    }

    /// <summary>Forgets the frames seen, for a scene whose code changed (a replay of the same code keeps them).</summary>
    public void Forget()
    {
        seen.Clear();
        judged = null;
        Result = null;
        Lines = [];
    }

    /// <summary>The next frame shown is judged again, even with the same number (a restart of the scene).</summary>
    public void Restarted() => judged = null;
}
