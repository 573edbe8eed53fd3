using System.Globalization;
using System.Text.Json;
using System.Text.Json.Serialization;
using GameFramework;
using GameHosting;

namespace GameApplication.Grading;

/// <summary>One frame of an exercise in a result: the PNGs the report holds for it (relative to the report folder), and how it compared.</summary>
/// <param name="Comparison">"99.995% of pixels within 2, worst delta 3 at (10,20)", or null when nothing was compared.</param>
public sealed record FrameSummary(int Frame, string? Student, string? Reference, string? Diff, string? Comparison);

/// <summary>
/// What is kept of one exercise once its report figures are written: the verdict and the numbers, never the images
/// (a class of students is held as these, so memory does not grow with the class).
/// </summary>
/// <param name="StudentClass">The student's class for the exercise ("" when there is none).</param>
/// <param name="Judged">"exact" (pixel diff with the reference) or "rubric" (items from the student's frames alone).</param>
/// <param name="Detail">The line the console prints: the matching fraction, the failed rubric items, or the failure's reason.</param>
/// <param name="Matching">Fraction of pixels within tolerance over all frames; null when nothing was compared.</param>
/// <param name="Prompt">The exercise's task as the catalogue words it (with <see cref="SectionTitle"/> and <see cref="Keys"/>, what the report shows).</param>
public sealed record ExerciseSummary(string Id, string Section, string SectionTitle, string Title, string Prompt, string Keys, string StudentClass,
    Outcome Outcome, string Judged, string Detail, double? Matching, int? WorstDelta, IReadOnlyList<RubricItem>? Rubric, IReadOnlyList<FrameSummary> Frames)
{
    [JsonIgnore] public bool Passed => Outcome == Outcome.Pass;

    /// <summary>The exercise's verdict, from a result whose frames were written to <paramref name="frames"/>.</summary>
    public static ExerciseSummary Of(ExerciseResult r, IReadOnlyList<FrameSummary> frames) => new(
        r.Exercise.Id, r.Exercise.Section, r.Exercise.SectionTitle, r.Exercise.Title, r.Exercise.Teaches, r.Exercise.Keys, r.StudentName, r.Outcome, Grading.Rubric.For(r.Exercise.Id) != null ? "rubric" : "exact",
        r.Describe(), r.Failure == null ? r.MatchingFraction : null, r.Failure == null ? r.WorstDelta : null, r.Failure == null ? r.Rubric : null, frames);
}

/// <summary>
/// A student's machine-readable result, <c>result.json</c> beside their report: what <c>check --merge</c> builds the
/// roster from without rendering anything again, and what a student repository's CI uploads. The format is
/// documented in docs/exercises.md; <see cref="Version"/> changes when a field changes meaning or goes away.
/// </summary>
/// <param name="Format">Always <see cref="FormatName"/>: a file that is not one of ours is refused by name.</param>
/// <param name="Student">The student's name: the report's title and the roster's row.</param>
/// <param name="Assembly">The file name of the assembly that was checked (no folder: the path is the checking machine's).</param>
/// <param name="Problem">Why the student could not be checked at all (no assembly, several, not loadable); then no exercises.</param>
public sealed record StudentResult(string Format, int Version, string Student, string? Assembly, string? Problem, IReadOnlyList<ExerciseSummary> Exercises)
{
    public const string FormatName = "opengl1x-check-result";
    public const int CurrentVersion = 1;
    public const string FileName = "result.json";

    public static StudentResult Of(string student, string? assembly, string? problem, IReadOnlyList<ExerciseSummary> exercises) =>
        new(FormatName, CurrentVersion, student, assembly == null ? null : Path.GetFileName(assembly), problem, exercises);

    [JsonIgnore] public int Passed => Exercises.Count(e => e.Passed);

    static readonly JsonSerializerOptions Options = new()
    {
        WriteIndented = true,
        PropertyNamingPolicy = JsonNamingPolicy.CamelCase,
        DefaultIgnoreCondition = JsonIgnoreCondition.WhenWritingNull,
        Converters = { new JsonStringEnumConverter<Outcome>(JsonNamingPolicy.KebabCaseLower) },
    };

    public string ToJson() => JsonSerializer.Serialize(this, Options) + "\n";

    /// <exception cref="IOException">The file cannot be written.</exception>
    public void Write(string folder) => AtomicFile.WriteAllText(Path.Combine(folder, FileName), ToJson());

    /// <summary>Reads a result file.</summary>
    /// <exception cref="UserError">The file is missing, not JSON, not a result file, or of a version this checker does not read; the message names it.</exception>
    public static StudentResult Read(string path)
    {
        string text;
        try { text = File.ReadAllText(path); }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException) { throw new UserError($"{path}: cannot read ({e.Message})"); }
        StudentResult? result;
        try
        {
            using (var document = JsonDocument.Parse(text))
            {
                var root = document.RootElement;
                if (root.ValueKind != JsonValueKind.Object || !root.TryGetProperty("format", out var format) || format.ValueKind != JsonValueKind.String
                    || format.GetString() != FormatName)
                    throw new UserError($"{path}: not a check result (no \"format\": \"{FormatName}\")");
                if (!root.TryGetProperty("version", out var version) || version.ValueKind != JsonValueKind.Number || version.GetInt32() != CurrentVersion)
                    throw new UserError($"{path}: result version {(root.TryGetProperty("version", out var v) ? v.ToString() : "missing")}; this checker reads version {CurrentVersion.ToString(CultureInfo.InvariantCulture)}");
            }
            result = JsonSerializer.Deserialize<StudentResult>(text, Options);
        }
        catch (JsonException e)
        {
            throw new UserError($"{path}: not valid JSON ({ExitCodes.OneLine(e.Message)})");
        }
        if (result is not { Student.Length: > 0, Exercises: not null } || result.Exercises.Any(e => e is not { Id.Length: > 0 }))
            throw new UserError($"{path}: a check result needs a student and a list of exercises with ids");
        return result;
    }
}
