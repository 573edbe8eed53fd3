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
/// The instructor's page for a <c>check</c> run: a summary table, then per exercise the prompt (book section
/// and what the scene teaches), the verdict, and student, reference and diff side by side for every frame.
/// Written as DIR/index.html with the PNGs in DIR/&lt;id&gt;/.
/// </summary>
public static class CheckReport
{
    /// <summary>The start of what the student's code printed, beside the report.</summary>
    public const string OutputFile = "student-output.txt";

    /// <returns>The path of index.html.</returns>
    /// <exception cref="UserError">The folder cannot be written.</exception>
    public static string Write(string folder, string title, IReadOnlyList<ExerciseResult> results)
    {
        var html = new HtmlPage(title, """
                body{font-family:system-ui,sans-serif;margin:1.5em;color:#222;max-width:1320px}
                table.summary{border-collapse:collapse;margin-bottom:2em}
                table.summary td,table.summary th{border:1px solid #ccc;padding:.3em .6em;text-align:left;white-space:nowrap}
                table.summary td.reason{white-space:normal}
                .PASS{color:#0a0;font-weight:bold}.FAIL{color:#c00;font-weight:bold}
                section{border-top:2px solid #ddd;padding-top:.5em;margin-top:1.5em}
                .prompt{background:#f4f4f4;padding:.5em .8em;border-left:4px solid #5f9ea0}
                .reason{color:#c00}
                figure{display:inline-block;margin:.2em;vertical-align:top}
                figure img{width:388px;image-rendering:pixelated;border:1px solid #999}
                figcaption{font-size:.85em;color:#555}
                .missing{width:388px;height:291px;display:flex;align-items:center;justify-content:center;background:#eee;border:1px dashed #999;color:#777}
                """);
        int passed = results.Count(r => r.Passed);
        html.Raw($"<h1>{Encode(title)}</h1><p>{passed} of {results.Count} exercise(s) pass. ")
            .Raw($"A frame passes when at most {(ImageDiff.DefaultMaxFraction * 100).ToString("0.0", CultureInfo.InvariantCulture)}% of its pixels differ by more than {ImageDiff.DefaultChannelTolerance} in a channel; ")
            .Raw("in the diff, magenta marks the pixels that differ, grey is the reference dimmed.</p>");

        html.Raw("<table class=summary><tr><th>exercise</th><th>section</th><th>student</th><th>result</th><th>matching</th><th>worst delta</th><th>reason</th></tr>");
        foreach (var r in results)
        {
            string verdict = r.Passed ? "PASS" : "FAIL";
            html.Raw($"<tr><td><a href=\"#{Encode(r.Exercise.Id)}\">{Encode(r.Exercise.Id)}</a></td>")
                .Raw($"<td>{Encode(r.Exercise.Section)} {Encode(r.Exercise.SectionTitle)}</td><td>{Encode(r.StudentName.Split('.')[^1])}</td>")
                .Raw($"<td class={verdict}>{verdict}</td>")
                .Raw($"<td>{(r.Failure == null ? ExerciseResult.Percent(r.MatchingFraction) : "–")}</td>")
                .Raw($"<td>{(r.Failure == null ? r.WorstDelta.ToString(CultureInfo.InvariantCulture) : "–")}</td>")
                .Raw($"<td class=reason>{Encode(r.Failure ?? r.RubricSummary ?? "")}</td></tr>");
        }
        html.Raw("</table>");

        foreach (var r in results)
        {
            var s = r.Exercise;
            string verdict = r.Passed ? "PASS" : "FAIL";
            html.Raw($"<section id=\"{Encode(s.Id)}\"><h2><span class={verdict}>{verdict}</span> {Encode(s.Id)} — {Encode(s.Title)}</h2>")
                .Raw($"<div class=prompt><b>Book {Encode(s.Section)} {Encode(s.SectionTitle)}.</b> {Encode(s.Teaches)}")
                .Raw(s.Keys.Length > 0 ? $"<br><b>Keys:</b> {Encode(s.Keys)}" : "")
                .Raw("</div>")
                .Raw($"<p>Student: <code>{Encode(r.StudentName)}</code>. {(r.Failure != null ? $"<span class=reason>{Encode(r.Failure)}</span>" : Encode(r.Describe()))}</p>");
            if (r.Rubric != null && r.Failure == null)
            {
                // Judged by its rubric: the items decide, the diff below is for the eye only.
                html.Raw("<p>Judged by a rubric from the student's frames alone (the diff with the reference below is not part of the verdict):</p><ul class=rubric>");
                foreach (var item in r.Rubric)
                    html.Raw($"<li><span class={(item.Passed ? "PASS" : "FAIL")}>{(item.Passed ? "PASS" : "FAIL")}</span> <b>{Encode(item.Name)}</b>: {Encode(item.Rule)} — {Encode(item.Detail)}</li>");
                html.Raw("</ul>");
            }
            foreach (var f in r.Frames)
            {
                html.Raw($"<h3>frame {f.Frame}{(f.Diff != null ? $": {Encode(f.Diff.Describe())}" : "")}</h3>")
                    .Raw(Figure(folder, s.Id, f.Frame, "student", f.Student, "student"))
                    .Raw(Figure(folder, s.Id, f.Frame, "reference", f.Reference, "reference"))
                    .Raw(Figure(folder, s.Id, f.Frame, "diff", f.Diff?.DiffImage, "diff (magenta = differs)"));
            }
            html.Raw("</section>");
        }

        string page = Path.Combine(folder, "index.html");
        try
        {
            AtomicFile.WriteAllText(Path.Combine(folder, "summary.csv"), Csv(results));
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
            foreach (var name in new[] { "index.html", "summary.csv", OutputFile })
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

    /// <summary>One row per exercise, for marking many students in a spreadsheet.</summary>
    public static string Csv(IReadOnlyList<ExerciseResult> results)
    {
        static string Field(string text) => text.Contains(',') || text.Contains('"') ? $"\"{text.Replace("\"", "\"\"")}\"" : text;
        var csv = new StringBuilder("exercise,section,student,result,matching,worst_delta,reason\n");
        foreach (var r in results)
            csv.Append(string.Join(',', Field(r.Exercise.Id), Field(r.Exercise.Section), Field(r.StudentName), r.Passed ? "PASS" : "FAIL",
                r.Failure == null ? r.MatchingFraction.ToString("0.000000", CultureInfo.InvariantCulture) : "",
                r.Failure == null ? r.WorstDelta.ToString(CultureInfo.InvariantCulture) : "", Field(r.Failure ?? r.RubricSummary ?? ""))).Append('\n');
        return csv.ToString();
    }

    static string Figure(string folder, string id, int frame, string kind, RgbaImage? image, string caption)
    {
        if (image == null) return $"<figure><div class=missing>no {Encode(kind)} image</div><figcaption>{Encode(caption)}</figcaption></figure>";
        string relative = $"{id}/frame-{frame}.{kind}.png";
        PngWriter.Write(Path.Combine(folder, id, $"frame-{frame}.{kind}.png"), image);
        return $"<figure><img src=\"{Encode(relative)}\" alt=\"{Encode(kind)} frame {frame}\"><figcaption>{Encode(caption)}</figcaption></figure>";
    }

    static string Encode(string text) => HtmlPage.Encode(text);
}
