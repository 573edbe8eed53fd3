using GameApplication.Reports;
using System.Globalization;
using System.Net;
using System.Text;
using GameApplication.Cli;
using GameFramework;
using GradingWorker;
using GameHosting;

namespace GameApplication.Grading;

/// <summary>One student of a class: their name (the folder's or the .dll's), their results, or why they could not be checked.</summary>
public sealed record StudentRow(string Student, string? Assembly, IReadOnlyList<ExerciseResult> Results, string? Problem)
{
    public int Passed => Results.Count(r => r.Passed);
}

/// <summary>
/// <c>check --all --class DIR</c>: every student of a class in one run. DIR holds one folder per student (with the
/// student's built .dll in it or in its bin/) or one .dll per student. Each student is checked as
/// <c>check --assembly</c> would, in processes of their own, so one student's crash, hang or missing file is that
/// student's FAIL and never stops the others; each gets a report in OUT/&lt;student&gt;/, and OUT/index.html is the
/// roster (students × exercises, each cell linking to the student's report) with OUT/roster.csv for a gradebook.
/// </summary>
public static class ClassRoster
{
    public static int Run(string classDir, string[] ids, bool all, string? assemblyPath, bool reference, string outDir, IsolationLimits limits,
        Isolation isolation, TextWriter stdout, TextWriter stderr)
    {
        if (assemblyPath != null || reference) throw new UserError("--class checks the students in DIR; it takes neither --assembly nor --reference");
        if (all == ids.Length > 0) throw new UserError("give exercise ids or --all (not both, not neither)");
        if (!Directory.Exists(classDir)) throw new UserError($"--class {classDir}: no such folder");
        var exercises = all ? CheckCommand.Exercises : ids.Distinct().Select(CheckCommand.FindExercise).ToList();
        var students = Students(classDir);
        if (students.Count == 0) throw new UserError($"--class {classDir}: no student folders or .dll files in it");
        string folder = OptionValues.CheckOutput("--out", outDir, isFolder: true);
        Directory.CreateDirectory(folder);

        var references = new CheckCommand.References(exercises, limits.Timeout);
        // Students are checked side by side, one per processor (each in processes of their own, so nothing of one
        // reaches another); each one's lines are kept and printed in roster order as soon as the students before
        // them are done, so the output reads the same whatever finishes first.
        var checkedStudents = students.Select(_ => new TaskCompletionSource<(StudentRow Row, string Lines, string Warnings)>()).ToArray();
        int next = -1;
        for (int worker = 0; worker < Math.Clamp(Environment.ProcessorCount, 1, students.Count); worker++)
            _ = Task.Factory.StartNew(() =>
            {
                for (int i; (i = Interlocked.Increment(ref next)) < students.Count;)
                {
                    var (name, assembly, problem) = students[i];
                    try { checkedStudents[i].SetResult(CheckStudent(name, assembly, problem, classDir, exercises, folder, references, limits, isolation)); }
                    catch (Exception e) { checkedStudents[i].SetException(e); } // EnvironmentError: reported below, in roster order
                }
            }, CancellationToken.None, TaskCreationOptions.LongRunning, TaskScheduler.Default);
        var rows = new List<StudentRow>();
        foreach (var check in checkedStudents)
        {
            (StudentRow Row, string Lines, string Warnings) result;
            try { result = check.Task.GetAwaiter().GetResult(); }
            catch (Exception)
            {
                // This machine cannot check anyone (an EnvironmentError): let the other students' checks end, with
                // their processes, before the error is reported, rethrown as itself.
                try { Task.WaitAll([.. checkedStudents.Select(c => c.Task)]); }
                catch (AggregateException) { } // the same error, from the others
                throw;
            }
            var (row, lines, warnings) = result;
            stdout.Write(lines);
            stderr.Write(warnings);
            rows.Add(row);
        }
        string page = Write(folder, exercises, rows);
        int everything = rows.Count(r => r.Problem == null && r.Passed == exercises.Count);
        stdout.WriteLine($"{everything} of {rows.Count} students passed every exercise; roster: {page}");
        return everything == rows.Count ? ExitCodes.Success : ExitCodes.Failure;
    }

    /// <summary>One student, checked as <c>check --assembly</c> would; their lines for stdout and stderr.</summary>
    static (StudentRow Row, string Lines, string Warnings) CheckStudent(string name, string? assembly, string? problem, string classDir,
        IReadOnlyList<SceneInfo> exercises, string folder, CheckCommand.References references, IsolationLimits limits, Isolation isolation)
    {
        var (stdout, stderr) = (new StringWriter(), new StringWriter());
        stdout.WriteLine($"== {name}");
        if (problem != null)
        {
            stdout.WriteLine($"FAIL  {name}: {problem}");
            return (new(name, assembly, [], problem), stdout.ToString(), "");
        }
        try
        {
            string studentOut = ReportFolder(folder, name);
            ExerciseDiscovery.CheckStudentAssembly(assembly!);
            Directory.CreateDirectory(studentOut);
            CheckReport.Prepare(studentOut);
            // A .dll directly in the class folder lies among the others': it alone goes into its sandbox.
            bool alone = string.Equals(Path.GetDirectoryName(Path.GetFullPath(assembly!)), Path.GetFullPath(classDir).TrimEnd(Path.DirectorySeparatorChar), StringComparison.Ordinal);
            var results = CheckCommand.CheckOne(exercises, assembly, false, studentOut, references, limits, isolation, stdout, stderr, out _, alone);
            stdout.WriteLine($"{results.Count(r => r.Passed)} of {results.Count} passed ({name})");
            return (new(name, assembly, results, null), stdout.ToString(), stderr.ToString());
        }
        catch (Exception e) when (e is UserError or SubmissionError)
        {
            stdout.WriteLine($"FAIL  {name}: {e.Message}");
            return (new(name, assembly, [], e.Message), stdout.ToString(), stderr.ToString());
        }
    }

    /// <summary>The students of DIR in name order: each sub-folder (its .dll) and each .dll directly in DIR.</summary>
    public static List<(string Name, string? Assembly, string? Problem)> Students(string classDir)
    {
        var students = new List<(string, string?, string?)>();
        foreach (var dll in Directory.GetFiles(classDir, "*.dll"))
            students.Add((Path.GetFileNameWithoutExtension(dll), dll, null));
        foreach (var dir in Directory.GetDirectories(classDir))
        {
            string name = Path.GetFileName(dir);
            // The student's own assembly: the .dll files of the folder (or of its build output) that are not the companion's.
            var candidates = Directory.GetFiles(dir, "*.dll").Where(IsStudents).ToList();
            if (candidates.Count == 0)
                candidates = Directory.GetFiles(dir, "*.dll", SearchOption.AllDirectories)
                    .Where(f => !f.Contains($"{Path.DirectorySeparatorChar}obj{Path.DirectorySeparatorChar}") && IsStudents(f)).ToList();
            var names = candidates.Select(Path.GetFileName).Distinct(StringComparer.OrdinalIgnoreCase).ToList();
            students.Add(names.Count == 1
                ? (name, candidates.OrderBy(f => f.Length).First(), null)
                : (name, null, names.Count == 0 ? $"no .dll in {name}/ (hand in the built assembly)" : $"several assemblies in {name}/: {string.Join(", ", names.Order(StringComparer.Ordinal))}"));
        }
        // A name becomes a folder of --out: made safe, and each one only once.
        var taken = new HashSet<string>(Reserved, StringComparer.OrdinalIgnoreCase);
        return students.OrderBy(s => s.Item1, StringComparer.Ordinal).Select(s => (SafeName(s.Item1, taken), s.Item2, s.Item3)).ToList();
    }

    /// <summary>The roster's own files in --out: no student's folder may be called so.</summary>
    static readonly string[] Reserved = ["index.html", "roster.csv", "summary.csv"];

    /// <summary>
    /// A submission's name as a folder name inside --out: path separators and control characters become '_', a name of
    /// dots only (".", "..", "...") or an empty one gets a leading '_', a long one is cut, and a name already taken
    /// (ignoring case, as some file systems do) gets "-2", "-3", ….
    /// </summary>
    public static string SafeName(string name, ISet<string> taken)
    {
        var safe = new StringBuilder();
        foreach (char c in name.Length > 100 ? name[..100] : name)
            safe.Append(char.IsControl(c) || c is '/' or '\\' or ':' or '\u2028' or '\u2029' || Path.GetInvalidFileNameChars().Contains(c) ? '_' : c);
        string result = safe.ToString().Trim();
        if (result.All(c => c == '.')) result = "_" + result;
        string unique = result;
        for (int n = 2; !taken.Add(unique); n++) unique = $"{result}-{n.ToString(CultureInfo.InvariantCulture)}";
        return unique;
    }

    /// <summary>OUT/&lt;student&gt;, checked to be a folder directly inside OUT whatever the name holds.</summary>
    /// <exception cref="UserError">It would not be.</exception>
    static string ReportFolder(string outDir, string student)
    {
        string root = Path.GetFullPath(outDir).TrimEnd(Path.DirectorySeparatorChar);
        string folder = Path.GetFullPath(Path.Combine(root, student));
        if (!string.Equals(Path.GetDirectoryName(folder), root, StringComparison.Ordinal) || Reserved.Contains(Path.GetFileName(folder), StringComparer.OrdinalIgnoreCase))
            throw new UserError($"{student}: not a name for a folder inside {outDir}");
        return folder;
    }

    static readonly string[] Companion = ["GameFramework", "Math_Implementation", "OpenTK", "GameApplication", "StbImageSharp", "StbImageWriteSharp"];

    static bool IsStudents(string dll) => !Companion.Contains(Path.GetFileNameWithoutExtension(dll), StringComparer.OrdinalIgnoreCase);

    /// <summary>Writes index.html (the roster) and roster.csv; returns the page's path.</summary>
    public static string Write(string folder, IReadOnlyList<SceneInfo> exercises, IReadOnlyList<StudentRow> rows)
    {
        static string E(string text) => HtmlPage.Encode(text);
        var html = new HtmlPage("Class roster", """
            body{font-family:system-ui,sans-serif;margin:1.5em;color:#222}
            table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:.25em .5em;text-align:center}
            th.ex{writing-mode:vertical-rl;transform:rotate(180deg);font-weight:normal;font-size:.85em}
            td.PASS{background:#d7f5d7}td.FAIL{background:#f8d3d3}td.student{text-align:left}td.problem{text-align:left;color:#a00}
            a{color:inherit}
            """);
        int complete = rows.Count(r => r.Problem == null && r.Passed == exercises.Count);
        html.Raw($"<h1>Class roster</h1><p class=summary>{rows.Count} students, {exercises.Count} exercises: " +
            $"<span id=complete>{complete}</span> passed every exercise, <span id=checked>{rows.Count(r => r.Problem == null)}</span> could be checked. " +
            "Each cell links to the student's report.</p>");
        html.Raw("<table class=roster><tr><th>student</th><th>passed</th>");
        foreach (var e in exercises) html.Raw($"<th class=ex>{E(e.Id)}</th>");
        html.Raw("</tr>");
        foreach (var row in rows)
        {
            html.Raw($"<tr class=student-row><td class=student>{(row.Problem == null ? $"<a href=\"{E(Uri.EscapeDataString(row.Student))}/index.html\">{E(row.Student)}</a>" : E(row.Student))}</td>");
            html.Raw($"<td class=passed>{row.Passed}/{exercises.Count}</td>");
            if (row.Problem != null)
            {
                html.Raw($"<td class=problem colspan={exercises.Count}>{E(row.Problem)}</td></tr>");
                continue;
            }
            foreach (var e in exercises)
            {
                var r = row.Results.FirstOrDefault(x => x.Exercise.Id == e.Id);
                string verdict = r?.Passed == true ? "PASS" : "FAIL";
                html.Raw($"<td class={verdict} title=\"{E(r?.Describe() ?? "not checked")}\"><a href=\"{E(Uri.EscapeDataString(row.Student))}/index.html#{E(e.Id)}\">{verdict}</a></td>");
            }
            html.Raw("</tr>");
        }
        html.Raw("</table>");
        string page = Path.Combine(folder, "index.html");
        AtomicFile.WriteAllText(page, html.ToString());
        AtomicFile.WriteAllText(Path.Combine(folder, "roster.csv"), Csv(exercises, rows));
        return page;
    }

    /// <summary>One row per student: name, exercises passed, then PASS/FAIL per exercise, then the problem if any.</summary>
    public static string Csv(IReadOnlyList<SceneInfo> exercises, IReadOnlyList<StudentRow> rows)
    {
        static string Field(string text)
        {
            // A cell a spreadsheet would run as a formula (OWASP's CSV injection): kept as text by a leading quote.
            if (text.Length > 0 && text[0] is '=' or '+' or '-' or '@' or '\t' or '\r') text = "'" + text;
            return text.Contains(',') || text.Contains('"') || text.Contains('\n') ? $"\"{text.Replace("\"", "\"\"")}\"" : text;
        }
        var csv = new StringBuilder("student,passed," + string.Join(',', exercises.Select(e => Field(e.Id))) + ",problem\n");
        foreach (var row in rows)
            csv.Append(Field(row.Student)).Append(',').Append(row.Passed.ToString(CultureInfo.InvariantCulture)).Append(',')
                .Append(string.Join(',', exercises.Select(e => row.Problem != null ? "" : row.Results.FirstOrDefault(r => r.Exercise.Id == e.Id)?.Passed == true ? "PASS" : "FAIL")))
                .Append(',').Append(Field(row.Problem ?? "")).Append('\n');
        return csv.ToString();
    }
}
