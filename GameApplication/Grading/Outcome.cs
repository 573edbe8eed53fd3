using System.Text.Json.Serialization;

namespace GameApplication.Grading;

/// <summary>
/// What became of one exercise of one student. Every page, CSV and result file says one of these, never a bare
/// FAIL for all: a class reads differently "wrong picture" from "never handed in" from "crashed".
/// </summary>
[JsonConverter(typeof(JsonStringEnumConverter<Outcome>))]
public enum Outcome
{
    /// <summary>Every frame matches the reference (exact), or every rubric item holds (rubric).</summary>
    Pass,
    /// <summary>The scene ran and drew a wrong picture (exact), failed a named rubric item, or left an OpenGL error.</summary>
    Fail,
    /// <summary>The scene threw, or its process died (stack overflow, access violation, Environment.Exit, out of memory).</summary>
    Crashed,
    /// <summary>The scene did not finish its frames within the time limit.</summary>
    TimedOut,
    /// <summary>No class of the student's assembly is marked with the exercise's id.</summary>
    NotSubmitted,
    /// <summary>The student's class is the starter, unchanged: nothing was attempted.</summary>
    UnchangedStarter,
}

/// <summary>How an <see cref="Outcome"/> is written in pages, CSV, result files and on the console.</summary>
public static class Outcomes
{
    /// <summary>Each outcome's label, roster symbol and code, in the enum's order.</summary>
    static readonly (string Label, string Short, string Code)[] Names =
    [
        ("PASS", "✓", "pass"), ("FAIL", "✗", "fail"), ("CRASHED", "!", "crashed"), ("TIMED OUT", "T", "timed-out"),
        ("NOT SUBMITTED", "–", "not-submitted"), ("UNCHANGED STARTER", "S", "unchanged-starter"),
    ];

    static (string Label, string Short, string Code) Of(Outcome outcome) =>
        (int)outcome >= 0 && (int)outcome < Names.Length ? Names[(int)outcome] : throw new ArgumentOutOfRangeException(nameof(outcome));

    /// <summary>"PASS", "FAIL", "CRASHED", "TIMED OUT", "NOT SUBMITTED", "UNCHANGED STARTER".</summary>
    public static string Label(this Outcome outcome) => Of(outcome).Label;

    /// <summary>The short form for a compact roster cell (the roster's legend spells them out).</summary>
    public static string Short(this Outcome outcome) => Of(outcome).Short;

    /// <summary>A CSS class and a machine-readable code: "pass", "fail", "crashed", "timed-out", "not-submitted", "unchanged-starter".</summary>
    public static string Code(this Outcome outcome) => Of(outcome).Code;

    /// <summary>The student did something for this exercise (it ran, right or wrong, or it broke).</summary>
    public static bool Attempted(this Outcome outcome) => outcome is not (Outcome.NotSubmitted or Outcome.UnchangedStarter);

    /// <summary>The CSS every page that shows outcomes shares (a colour per outcome class).</summary>
    public const string Css = """
        .pass{color:#080;font-weight:bold}.fail{color:#c00;font-weight:bold}.crashed{color:#a0f;font-weight:bold}
        .timed-out{color:#c60;font-weight:bold}.not-submitted{color:#777}.unchanged-starter{color:#777;font-style:italic}
        td.pass{background:#d7f5d7}td.fail{background:#f8d3d3}td.crashed{background:#ecd5fb}td.timed-out{background:#fbe3c8}
        td.not-submitted{background:#eee}td.unchanged-starter{background:#eee}
        """;
}
