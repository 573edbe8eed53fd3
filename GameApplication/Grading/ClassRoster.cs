using GameApplication.Reports;
using System.Globalization;
using System.Runtime;
using System.Net;
using System.Text;
using GameApplication.Cli;
using GameFramework;
using GradingWorker;
using GameHosting;

namespace GameApplication.Grading;

/// <summary>
/// <c>check --all --class DIR</c>: every student of a class in one run. DIR holds one folder per student (with the
/// student's built .dll in it or in its bin/) or one .dll per student. Each student is checked as
/// <c>check --assembly</c> would, in processes of their own, so one student's crash, hang or missing file is that
/// student's outcome and never stops the others; each gets a report in OUT/&lt;student&gt;/ (written, and its images
/// released, before the student's summary joins the roster), and OUT/index.html is the roster (students × exercises,
/// each cell linking to the student's report) with OUT/roster.csv for a gradebook and OUT/junit.xml.
/// <c>check --merge DIR</c> builds the same roster from the students' result.json files without rendering.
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
        var checkedStudents = students.Select(_ => new TaskCompletionSource<(StudentResult Row, string Lines, string Warnings)>()).ToArray();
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
        var rows = new List<StudentResult>();
        foreach (var check in checkedStudents)
        {
            (StudentResult Row, string Lines, string Warnings) result;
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
        string page = Write(folder, [.. exercises.Select(e => e.Id)], rows.Select(r => (r, r.Problem == null ? $"{Uri.EscapeDataString(r.Student)}/index.html" : null)).ToList());
        int everything = rows.Count(r => r.Problem == null && r.Passed == exercises.Count);
        stdout.WriteLine($"{everything} of {rows.Count} students passed every exercise; roster: {page}");
        return everything == rows.Count ? ExitCodes.Success : ExitCodes.Failure;
    }

    /// <summary>One student, checked as <c>check --assembly</c> would; their lines for stdout and stderr.</summary>
    static (StudentResult Row, string Lines, string Warnings) CheckStudent(string name, string? assembly, string? problem, string classDir,
        IReadOnlyList<SceneInfo> exercises, string folder, CheckCommand.References references, IsolationLimits limits, Isolation isolation)
    {
        var (stdout, stderr) = (new StringWriter(), new StringWriter());
        stdout.WriteLine($"== {name}");
        if (problem != null)
        {
            stdout.WriteLine($"{"NOT CHECKED",-17}  {name}: {problem}");
            return (StudentResult.Of(name, assembly, problem, []), stdout.ToString(), "");
        }
        try
        {
            string studentOut = ReportFolder(folder, name);
            ExerciseDiscovery.CheckStudentAssembly(assembly!);
            Directory.CreateDirectory(studentOut);
            CheckReport.Prepare(studentOut);
            // A .dll directly in the class folder lies among the others': it alone goes into its sandbox.
            bool alone = string.Equals(Path.GetDirectoryName(Path.GetFullPath(assembly!)), Path.GetFullPath(classDir).TrimEnd(Path.DirectorySeparatorChar), StringComparison.Ordinal);
            var result = CheckCommand.CheckOne(name, exercises, assembly, false, studentOut, references, limits, isolation, stdout, stderr, out _, alone);
            stdout.WriteLine($"{result.Passed} of {result.Exercises.Count} passed ({name})");
            // The student's frames (1.9 MB each, on the large-object heap, which is not compacted by itself) are garbage
            // now: compact it once, so the next student reuses the memory instead of the heap growing with the class.
            GCSettings.LargeObjectHeapCompactionMode = GCLargeObjectHeapCompactionMode.CompactOnce;
            GC.Collect();
            return (result, stdout.ToString(), stderr.ToString());
        }
        catch (Exception e) when (e is UserError or SubmissionError)
        {
            stdout.WriteLine($"{"NOT CHECKED",-17}  {name}: {e.Message}");
            return (StudentResult.Of(name, assembly, e.Message, []), stdout.ToString(), stderr.ToString());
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

    /// <summary>
    /// <c>check --merge DIR</c>: the roster of the result.json files found under <paramref name="resultsDir"/> (at any
    /// depth: one folder per student, as CI artifacts download), in student order, without rendering anything. Each
    /// row links to the report beside its result file when there is one. A file that is not a result is an error
    /// naming it; two results for one student are an error naming both.
    /// </summary>
    public static int Merge(string resultsDir, string outDir, TextWriter stdout)
    {
        if (!Directory.Exists(resultsDir)) throw new UserError($"--merge {resultsDir}: no such folder");
        string folder = OptionValues.CheckOutput("--out", outDir, isFolder: true);
        var files = Directory.GetFiles(resultsDir, StudentResult.FileName, SearchOption.AllDirectories).Order(StringComparer.Ordinal).ToList();
        if (files.Count == 0) throw new UserError($"--merge {resultsDir}: no {StudentResult.FileName} in it or its folders");
        var rows = new List<(StudentResult Result, string? Link, string File)>();
        foreach (var file in files)
        {
            var result = StudentResult.Read(file);
            if (rows.FirstOrDefault(r => r.Result.Student == result.Student) is { Result: not null } twin)
                throw new UserError($"{file}: a second result for {result.Student} (the first: {twin.File})");
            string report = Path.Combine(Path.GetDirectoryName(file)!, "index.html");
            rows.Add((result, File.Exists(report) ? HtmlPage.Link(folder, report) : null, file));
        }
        rows.Sort((a, b) => string.CompareOrdinal(a.Result.Student, b.Result.Student));
        // The exercises: the catalogue's that any result holds, in book order, then any this checker does not know.
        var held = rows.SelectMany(r => r.Result.Exercises.Select(e => e.Id)).Distinct().ToList();
        var ids = CheckCommand.Exercises.Select(e => e.Id).Where(held.Contains).Concat(held.Where(id => !CheckCommand.Exercises.Any(e => e.Id == id))).ToList();
        string page = Write(folder, ids, [.. rows.Select(r => (r.Result, r.Link))]);
        int everything = rows.Count(r => r.Result.Problem == null && ids.All(id => r.Result.Exercises.Any(e => e.Id == id && e.Passed)));
        stdout.WriteLine($"{rows.Count} result file(s) merged; {everything} of {rows.Count} students passed every exercise; roster: {page}");
        return ExitCodes.Success;
    }

    /// <summary>
    /// Writes index.html (the roster), roster.csv and junit.xml; returns the page's path. The roster fits a 1280-px
    /// screen for the 31 exercises: compact cells (a symbol, the outcome on hover and in the legend), the exercise
    /// names written upwards, the student's name and score sticky at the left when the table scrolls.
    /// </summary>
    public static string Write(string folder, IReadOnlyList<string> exercises, IReadOnlyList<(StudentResult Result, string? Link)> rows)
    {
        static string E(string text) => HtmlPage.Encode(text);
        var html = new HtmlPage("Class roster", Outcomes.Css + """
            body{margin:1em}
            .scroll{overflow-x:auto;max-width:100%}
            table.roster{border-collapse:separate;border-spacing:0;font-size:.85em}
            table.roster td,table.roster th{border:1px solid #ccc;border-width:0 1px 1px 0;padding:2px 3px;text-align:center;min-width:22px}
            th.ex{writing-mode:vertical-rl;transform:rotate(180deg);font-weight:normal;height:15em;white-space:nowrap;text-align:left}
            .student{position:sticky;left:0;background:#fafafa;text-align:left;z-index:1;max-width:11em;overflow:hidden;text-overflow:ellipsis;white-space:nowrap}
            .passed{position:sticky;left:11.5em;background:#fafafa;z-index:1}
            table.roster th.student,table.roster td.student{min-width:11em;text-align:left}
            table.roster td.passed{min-width:3em}
            td.problem{text-align:left;color:#a00}
            table.roster a{color:inherit;text-decoration:none;display:block}
            .legend span{margin-right:1em;padding:0 .3em}
            """);
        int complete = rows.Count(r => r.Result.Problem == null && exercises.All(id => r.Result.Exercises.Any(e => e.Id == id && e.Passed)));
        html.Raw($"<h1>Class roster</h1><p class=summary>{rows.Count} students, {exercises.Count} exercises: " +
            $"<span id=complete>{complete}</span> passed every exercise, <span id=checked>{rows.Count(r => r.Result.Problem == null)}</span> could be checked. " +
            "Each cell links to the student's report.</p><p class=legend>");
        foreach (var o in Enum.GetValues<Outcome>()) html.Raw($"<span class={o.Code()}>{E(o.Short())} {E(o.Label())}</span>");
        html.Raw("</p><div class=scroll><table class=roster><tr><th class=student>student</th><th class=passed>passed</th>");
        foreach (var id in exercises) html.Raw($"<th class=ex>{E(id)}</th>");
        html.Raw("</tr>");
        foreach (var (row, link) in rows)
        {
            html.Raw($"<tr class=student-row><td class=student title=\"{E(row.Student)}\">{(link != null ? $"<a href=\"{E(link)}\">{E(row.Student)}</a>" : E(row.Student))}</td>");
            html.Raw($"<td class=passed>{row.Passed}/{exercises.Count}</td>");
            if (row.Problem != null)
            {
                html.Raw($"<td class=problem colspan={exercises.Count}>{E(row.Problem)}</td></tr>");
                continue;
            }
            foreach (var id in exercises)
            {
                var e = row.Exercises.FirstOrDefault(x => x.Id == id);
                if (e == null) { html.Raw("<td class=not-checked title=\"not checked\"></td>"); continue; }
                string text = E(e.Outcome.Short());
                html.Raw($"<td class=\"{e.Outcome.Code()}\" data-outcome=\"{E(e.Outcome.Label())}\" title=\"{E(id)}: {E(e.Outcome.Label())}: {E(e.Detail)}\">")
                    .Raw(link != null ? $"<a href=\"{E(link)}#{E(id)}\">{text}</a>" : text).Raw("</td>");
            }
            html.Raw("</tr>");
        }
        html.Raw("</table></div>");
        string page = Path.Combine(folder, "index.html");
        var results = rows.Select(r => r.Result).ToList();
        try
        {
            AtomicFile.WriteAllText(page, html.ToString());
            AtomicFile.WriteAllText(Path.Combine(folder, "roster.csv"), Csv(exercises, results));
            AtomicFile.WriteAllText(Path.Combine(folder, "junit.xml"), AutograderFormats.JUnit(results));
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new UserError($"{page}: cannot write the roster ({e.Message})");
        }
        return page;
    }

    /// <summary>One row per student: name, exercises passed, then the outcome per exercise (as the pages write it), then the problem if any.</summary>
    public static string Csv(IReadOnlyList<string> exercises, IReadOnlyList<StudentResult> rows)
    {
        var csv = new Reports.Csv(["student", "passed", .. exercises, "problem"]);
        foreach (var row in rows)
            csv.Row([row.Student, row.Passed.ToString(CultureInfo.InvariantCulture),
                .. exercises.Select(id => row.Problem != null ? "" : row.Exercises.FirstOrDefault(r => r.Id == id)?.Outcome.Label() ?? ""),
                row.Problem ?? ""]);
        return csv.ToString();
    }
}
