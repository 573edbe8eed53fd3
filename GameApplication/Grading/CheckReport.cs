using GameApplication.Reports;
using GameFramework;
using System.Globalization;
using System.Net;
using System.Text;
using GameFramework.Imaging;
using GameHosting.Imaging;
using GameHosting;

namespace GameApplication.Grading;

/// <summary>
/// The page of one student's <c>check</c> run, titled with the student's name: a summary table (the exercises the
/// student attempted first), then per exercise the prompt (book section and what the scene teaches), the outcome, the
/// rubric items, and for every frame the student's picture over the reference's at 1:1 (a slider and a flicker to
/// compare, a click to zoom) with the diff. Written as DIR/index.html with the PNGs in DIR/&lt;id&gt;/, beside
/// summary.csv and the machine-readable DIR/result.json (<see cref="StudentResult"/>).
/// </summary>
/// <remarks>
/// The PNGs are written by <see cref="WriteFrames"/> as each exercise is judged, which keeps only the
/// <see cref="ExerciseSummary"/>: a student's images are released before the next exercise, and a class is held as
/// summaries (docs/benchmarks.md has the memory this saves).
/// </remarks>
public static class CheckReport
{
    /// <summary>The start of what the student's code printed, beside the report.</summary>
    public const string OutputFile = "student-output.txt";

    const string Style = """
        body{max-width:1660px}
        table.summary{margin-bottom:2em}
        table.summary td,table.summary th{padding:.3em .6em;white-space:nowrap}
        table.summary td.reason{white-space:normal}
        tr.unattempted td{color:#777}
        section{border-top:2px solid #ddd;padding-top:.5em;margin-top:1.5em}
        .prompt{background:#f4f4f4;padding:.5em .8em;border-left:4px solid #5f9ea0}
        .reason{color:#c00}
        figure img{max-width:none;width:800px}
        figure.zoom img{width:1600px}
        .missing{width:800px;height:600px}
        """;

    /// <summary>Writes the figures of <paramref name="result"/> (student, reference, diff per frame) into DIR/&lt;id&gt;/ and returns what is kept of it.</summary>
    /// <exception cref="UserError">The folder cannot be written.</exception>
    public static ExerciseSummary WriteFrames(string folder, ExerciseResult result)
    {
        var frames = new List<FrameSummary>();
        try
        {
            foreach (var f in result.Frames)
                frames.Add(new(f.Frame, Png(folder, result.Exercise.Id, f.Frame, "student", f.Student), Png(folder, result.Exercise.Id, f.Frame, "reference", f.Reference),
                    Png(folder, result.Exercise.Id, f.Frame, "diff", f.Diff?.DiffImage), f.Diff?.Describe()));
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new UserError($"{folder}: cannot write the report's frames ({e.Message})");
        }
        return ExerciseSummary.Of(result, frames);
    }

    static string? Png(string folder, string id, int frame, string kind, RgbaImage? image)
    {
        if (image == null) return null;
        string relative = $"{id}/frame-{frame}.{kind}.png";
        PngWriter.Write(Path.Combine(folder, id, $"frame-{frame}.{kind}.png"), image);
        return relative;
    }

    /// <summary>The exercises the student attempted (it ran, right or wrong, or broke) first, each group in book order.</summary>
    public static IEnumerable<ExerciseSummary> AttemptedFirst(IEnumerable<ExerciseSummary> exercises) =>
        exercises.Select((e, i) => (e, i)).OrderBy(x => x.e.Outcome.Attempted() ? 0 : 1).ThenBy(x => x.i).Select(x => x.e);

    /// <summary>Writes the figures of <paramref name="results"/> and then the report of <paramref name="student"/>.</summary>
    public static string Write(string folder, string student, IReadOnlyList<ExerciseResult> results) =>
        Write(folder, StudentResult.Of(student, null, null, [.. results.Select(r => WriteFrames(folder, r))]));

    /// <summary>Writes index.html, summary.csv and result.json for <paramref name="result"/>.</summary>
    /// <returns>The path of index.html.</returns>
    /// <exception cref="UserError">The folder cannot be written.</exception>
    public static string Write(string folder, StudentResult result)
    {
        var html = new HtmlPage(result.Student, Outcomes.Css + Style);
        var exercises = AttemptedFirst(result.Exercises).ToList();
        int passed = result.Passed, attempted = exercises.Count(e => e.Outcome.Attempted());
        html.Raw($"<h1>{Encode(result.Student)}</h1><p>{passed} of {result.Exercises.Count} exercise(s) pass; {attempted} attempted")
            .Raw(result.Assembly != null ? $" (<code>{Encode(result.Assembly)}</code>)" : "").Raw(". ")
            .Raw($"An exact exercise passes when at most {(ImageDiff.DefaultMaxFraction * 100).ToString("0.0", CultureInfo.InvariantCulture)}% of each frame's pixels differ by more than {ImageDiff.DefaultChannelTolerance} in a channel; ")
            .Raw("a rubric exercise when every item holds. Frames are shown at their size (800x600): click one to zoom; the slider uncovers the reference under the student's frame, ")
            .Raw("flicker alternates them; in the diff, magenta marks the pixels that differ, grey is the reference dimmed.</p>");
        if (result.Problem != null) html.Raw($"<p class=reason>{Encode(result.Problem)}</p>");

        html.Raw("<table class=summary><tr><th>exercise</th><th>section</th><th>result</th><th>judged</th><th>class</th><th>detail</th></tr>");
        foreach (var e in exercises)
            html.Raw($"<tr{(e.Outcome.Attempted() ? "" : " class=unattempted")}><td><a href=\"#{Encode(e.Id)}\">{Encode(e.Id)}</a></td>")
                .Raw($"<td>{Encode(e.Section)}</td><td class={e.Outcome.Code()}>{Encode(e.Outcome.Label())}</td><td>{Encode(e.Judged)}</td>")
                .Raw($"<td>{Encode(e.StudentClass.Split('.')[^1])}</td><td class=reason>{(e.Passed ? "" : Encode(e.Detail))}</td></tr>");
        html.Raw("</table>");

        foreach (var e in exercises)
        {
            html.Raw($"<section id=\"{Encode(e.Id)}\"><h2><span class={e.Outcome.Code()}>{Encode(e.Outcome.Label())}</span> {Encode(e.Id)} — {Encode(e.Title)}</h2>")
                .Raw($"<div class=prompt><b>Book {Encode(e.Section)} {Encode(e.SectionTitle)}.</b> {Encode(e.Prompt)}")
                .Raw(e.Keys.Length > 0 ? $"<br><b>Keys:</b> {Encode(e.Keys)}" : "")
                .Raw("</div>")
                .Raw($"<p>{(e.StudentClass.Length > 0 ? $"Class <code>{Encode(e.StudentClass)}</code>. " : "")}{(e.Passed ? Encode(e.Detail) : $"<span class=reason>{Encode(e.Detail)}</span>")}</p>");
            if (e.Rubric != null)
            {
                // Judged by its rubric: the items decide, the diff below is for the eye only.
                html.Raw("<p>Judged by a rubric from the student's frames alone (the diff with the reference below is not part of the verdict):</p><ul class=rubric>");
                foreach (var item in e.Rubric)
                    html.Raw($"<li><span class={(item.Passed ? "pass" : "fail")}>{(item.Passed ? "PASS" : "FAIL")}</span> <b>{Encode(item.Name)}</b>: {Encode(item.Rule)} — {Encode(item.Detail)}</li>");
                html.Raw("</ul>");
            }
            if (e.Outcome.Attempted())
                foreach (var f in e.Frames)
                {
                    html.Raw($"<h3>frame {f.Frame}{(f.Comparison != null ? $": {Encode(f.Comparison)}" : "")}</h3>");
                    html.Raw(f.Student != null && f.Reference != null
                        ? HtmlPage.Figure(f.Student, "student over reference:", $"student frame {f.Frame}", (f.Reference, $"reference frame {f.Frame}"))
                        : HtmlPage.Figure(f.Student, "student", $"student frame {f.Frame}") + HtmlPage.Figure(f.Reference, "reference", $"reference frame {f.Frame}"));
                    if (f.Diff != null) html.Raw(HtmlPage.Figure(f.Diff, "diff (magenta = differs)", $"diff frame {f.Frame}"));
                }
            html.Raw("</section>");
        }

        string page = Path.Combine(folder, "index.html");
        try
        {
            AtomicFile.WriteAllText(Path.Combine(folder, "summary.csv"), Csv(result));
            result.Write(folder);
            AtomicFile.WriteAllText(page, html.ToString());
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new UserError($"{page}: cannot write the report ({e.Message})");
        }
        return page;
    }

    /// <summary>
    /// Readies <paramref name="folder"/> for a new report: the files an earlier report wrote there (index.html,
    /// summary.csv, the frames in one folder per exercise) are deleted, so no PNG of the previous student is
    /// left beside the new one. Nothing else in the folder is touched.
    /// </summary>
    /// <exception cref="UserError">The earlier report cannot be deleted.</exception>
    public static void Prepare(string folder)
    {
        try
        {
            foreach (var name in new[] { "index.html", "summary.csv", OutputFile, StudentResult.FileName })
                File.Delete(Path.Combine(folder, name));
            if (!Directory.Exists(folder)) return;
            foreach (var sub in Directory.GetDirectories(folder))
            {
                foreach (var frame in Directory.GetFiles(sub, "frame-*.png").Where(IsReportFrame)) File.Delete(frame);
                if (!Directory.EnumerateFileSystemEntries(sub).Any()) Directory.Delete(sub);
            }
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new UserError($"{folder}: cannot clear the earlier report ({e.Message})");
        }
    }

    static bool IsReportFrame(string path) =>
        Path.GetFileName(path).Split('.') is [var frame, "student" or "reference" or "diff", "png"] && frame.StartsWith("frame-", StringComparison.Ordinal);

    /// <summary>One row per exercise (attempted first), for marking in a spreadsheet: the outcome as the page writes it.</summary>
    public static string Csv(StudentResult result)
    {
        var csv = new Reports.Csv("exercise", "section", "student", "class", "result", "judged", "matching", "worst_delta", "detail");
        foreach (var e in AttemptedFirst(result.Exercises))
            csv.Row(e.Id, e.Section, result.Student, e.StudentClass, e.Outcome.Label(), e.Judged,
                e.Matching?.ToString("0.000000", CultureInfo.InvariantCulture) ?? "", e.WorstDelta?.ToString(CultureInfo.InvariantCulture) ?? "",
                e.Passed ? "" : e.Detail);
        return csv.ToString();
    }

    static string Encode(string text) => HtmlPage.Encode(text);
}
