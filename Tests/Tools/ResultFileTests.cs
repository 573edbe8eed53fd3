using System.Text.Json;
using System.Xml.Linq;
using GameApplication.Grading;
using GameApplication.Reports;
using Tests.Support;

namespace Tests.Tools;

/// <summary>
/// The machine-readable results: result.json round-trips and has the documented shape, Gradescope's results.json and
/// JUnit XML have the shapes their documentation gives (checked by hand-written schema checks below, nothing fetched),
/// <c>check --merge</c> builds one roster from several students' result files without rendering, and the one CSV
/// writer defuses formulas and quotes what must be quoted.
/// </summary>
public class ResultFileTests
{
    static ExerciseSummary Exercise(string id, Outcome outcome, string detail, string judged = "exact", IReadOnlyList<RubricItem>? rubric = null) =>
        new(id, "1.4.7", "Polygons", id + " title", "the prompt", "", outcome == Outcome.NotSubmitted ? "" : "Student." + id, outcome, judged, detail,
            outcome is Outcome.Pass or Outcome.Fail ? 0.97 : null, outcome is Outcome.Pass or Outcome.Fail ? 12 : null, rubric,
            outcome.Attempted() ? [new FrameSummary(0, $"{id}/frame-0.student.png", $"{id}/frame-0.reference.png", $"{id}/frame-0.diff.png", "1 pixel differs")] : []);

    /// <summary>One student of every outcome, with text a spreadsheet or an XML writer could trip on.</summary>
    static StudentResult EveryOutcome(string student) => StudentResult.Of(student, "/home/x/" + student + ".dll", null,
    [
        Exercise("polygon-modes", Outcome.Pass, "rubric 3/3 items pass", "rubric", [new("five squares", "five squares", true, "2 filled, 3 outlines")]),
        Exercise("culling", Outcome.Fail, "rubric 1/2, failed: culled (9000 px drawn)", "rubric", [new("culled", "nothing drawn", false, "9000 px")]),
        Exercise("polygon-smooth", Outcome.Crashed, "threw InvalidOperationException: =HYPERLINK(\"x\") \u0001 \"quoted\", a, b"),
        Exercise("rotate", Outcome.TimedOut, "timed out: no result after 3 s"),
        Exercise("scale-quarter", Outcome.NotSubmitted, "no class in X is marked [Exercise(\"scale-quarter\")]"),
        Exercise("box-demo", Outcome.UnchangedStarter, "unchanged from the starter"),
    ]);

    [TestCase("=1+2", "'=1+2")]
    [TestCase("+1", "'+1")]
    [TestCase("-1", "'-1")]
    [TestCase("@SUM(A1)", "'@SUM(A1)")]
    [TestCase("\tx", "'\tx")]
    [TestCase("plain", "plain")]
    [TestCase("a,b", "\"a,b\"")]
    [TestCase("say \"hi\"", "\"say \"\"hi\"\"\"")]
    [TestCase("two\nlines", "\"two\nlines\"")]
    [TestCase("cr\rlf", "\"cr\rlf\"")]
    [TestCase("=a,\"b\"", "\"'=a,\"\"b\"\"\"")]
    [TestCase("", "")]
    public void CsvFieldsAreQuotedAndFormulasDefused(string value, string field) => Assert.That(Csv.Field(value), Is.EqualTo(field));

    [Test]
    public void ACsvRowReadsBackAsItsValues()
    {
        string[] values = ["=cmd|' /C calc'!A0", "a,b", "say \"hi\"", "two\r\nlines", " padded ", "plain"];
        var rows = ParseCsv(new Csv("h1", "h2", "h3", "h4", "h5", "h6").Row(values).ToString());
        Assert.That(rows, Has.Count.EqualTo(2));
        Assert.That(rows[1], Is.EqualTo(new[] { "'=cmd|' /C calc'!A0", "a,b", "say \"hi\"", "two\r\nlines", " padded ", "plain" }));
    }

    /// <summary>RFC 4180, as a spreadsheet reads it: quoted fields may hold commas, doubled quotes and line breaks; rows end in CRLF.</summary>
    static List<string[]> ParseCsv(string text)
    {
        var rows = new List<string[]>();
        var row = new List<string>();
        var field = new System.Text.StringBuilder();
        bool quoted = false;
        for (int i = 0; i < text.Length; i++)
        {
            char c = text[i];
            if (quoted)
            {
                if (c == '"' && i + 1 < text.Length && text[i + 1] == '"') { field.Append('"'); i++; }
                else if (c == '"') quoted = false;
                else field.Append(c);
            }
            else if (c == '"') quoted = true;
            else if (c == ',') { row.Add(field.ToString()); field.Clear(); }
            else if (c == '\r' && i + 1 < text.Length && text[i + 1] == '\n') { row.Add(field.ToString()); field.Clear(); rows.Add([.. row]); row.Clear(); i++; }
            else field.Append(c);
        }
        Assert.That(quoted, Is.False, "an unclosed quote");
        Assert.That(field.Length + row.Count, Is.Zero, "the last row ends with CRLF");
        return rows;
    }

    [Test]
    public void TheResultFileRoundTripsAndHasTheDocumentedShape()
    {
        var result = EveryOutcome("alice");
        string json = result.ToJson();
        using (var document = JsonDocument.Parse(json))
        {
            var root = document.RootElement;
            AssertKeys(root, required: ["format", "version", "student", "exercises"], optional: ["assembly", "problem"]);
            Assert.That(root.GetProperty("format").GetString(), Is.EqualTo("opengl1x-check-result"));
            Assert.That(root.GetProperty("version").GetInt32(), Is.EqualTo(1));
            Assert.That(root.GetProperty("assembly").GetString(), Is.EqualTo("alice.dll"), "no folder of the checking machine");
            foreach (var e in root.GetProperty("exercises").EnumerateArray())
            {
                AssertKeys(e, required: ["id", "section", "sectionTitle", "title", "prompt", "keys", "studentClass", "outcome", "judged", "detail", "frames"],
                    optional: ["matching", "worstDelta", "rubric"]);
                Assert.That(e.GetProperty("outcome").GetString(), Is.AnyOf("pass", "fail", "crashed", "timed-out", "not-submitted", "unchanged-starter"));
                Assert.That(e.GetProperty("judged").GetString(), Is.AnyOf("exact", "rubric"));
                if (e.TryGetProperty("rubric", out var rubric))
                    foreach (var item in rubric.EnumerateArray()) AssertKeys(item, required: ["name", "rule", "passed", "detail"], optional: []);
                foreach (var frame in e.GetProperty("frames").EnumerateArray())
                    AssertKeys(frame, required: ["frame"], optional: ["student", "reference", "diff", "comparison"]);
            }
            Assert.That(root.GetProperty("exercises").EnumerateArray().Select(e => e.GetProperty("outcome").GetString()),
                Is.EqualTo(new[] { "pass", "fail", "crashed", "timed-out", "not-submitted", "unchanged-starter" }));
        }
        string folder = Fresh("result-roundtrip");
        result.Write(folder);
        var back = StudentResult.Read(Path.Combine(folder, StudentResult.FileName));
        Assert.That(back.ToJson(), Is.EqualTo(json));
        Assert.That(back.Exercises.Select(e => e.Outcome), Is.EqualTo(result.Exercises.Select(e => e.Outcome)));
    }

    [TestCase("not json at all", "not valid JSON")]
    [TestCase("{\"format\":\"something-else\",\"version\":1}", "not a check result")]
    [TestCase("{\"format\":\"opengl1x-check-result\",\"version\":99,\"student\":\"x\",\"exercises\":[]}", "result version 99")]
    [TestCase("{\"format\":\"opengl1x-check-result\",\"version\":1,\"exercises\":[]}", "needs a student")]
    public void ABadResultFileIsAnErrorNamingIt(string text, string message)
    {
        string path = Path.Combine(Fresh("result-bad"), StudentResult.FileName);
        File.WriteAllText(path, text);
        var e = Assert.Throws<GameApplication.UserError>(() => StudentResult.Read(path))!;
        Assert.That(e.Message, Does.StartWith(path).And.Contain(message));
    }

    /// <summary>
    /// Gradescope's autograder specification ("Output format"): top-level score, execution_time, output,
    /// output_format, test_output_format, test_name_format, visibility, stdout_visibility, extra_data, tests and
    /// leaderboard, all optional but a score where the tests carry none; each test score, max_score, status
    /// ("passed"/"failed"), name, name_format, number, output, output_format, tags, visibility, extra_data.
    /// Visibility is one of hidden, after_due_date, after_published, visible.
    /// </summary>
    [Test]
    public void GradescopeResultsHaveTheDocumentedShape()
    {
        var result = EveryOutcome("alice");
        using var document = JsonDocument.Parse(AutograderFormats.Gradescope(result));
        var root = document.RootElement;
        string[] visibilities = ["hidden", "after_due_date", "after_published", "visible"];
        AssertKeys(root, required: ["score", "tests"], optional: ["max_score", "execution_time", "output", "output_format", "test_output_format",
            "test_name_format", "visibility", "stdout_visibility", "extra_data", "leaderboard"]);
        Assert.That(root.GetProperty("score").ValueKind, Is.EqualTo(JsonValueKind.Number));
        Assert.That(root.GetProperty("visibility").GetString(), Is.AnyOf(visibilities));
        Assert.That(root.GetProperty("stdout_visibility").GetString(), Is.AnyOf(visibilities));
        var tests = root.GetProperty("tests").EnumerateArray().ToList();
        Assert.That(tests, Has.Count.EqualTo(result.Exercises.Count));
        foreach (var test in tests)
        {
            AssertKeys(test, required: ["score", "max_score", "name", "output", "visibility"],
                optional: ["status", "name_format", "number", "output_format", "tags", "extra_data"]);
            Assert.That(test.GetProperty("score").ValueKind, Is.EqualTo(JsonValueKind.Number));
            Assert.That(test.GetProperty("max_score").GetDouble(), Is.EqualTo(1.0));
            Assert.That(test.GetProperty("status").GetString(), Is.AnyOf("passed", "failed"));
            Assert.That(test.GetProperty("visibility").GetString(), Is.AnyOf(visibilities));
            Assert.That(test.GetProperty("number").ValueKind, Is.EqualTo(JsonValueKind.String));
        }
        Assert.Multiple(() =>
        {
            Assert.That(root.GetProperty("score").GetDouble(), Is.EqualTo(tests.Sum(t => t.GetProperty("score").GetDouble())));
            Assert.That(root.GetProperty("max_score").GetDouble(), Is.EqualTo(6));
            Assert.That(tests.Select(t => t.GetProperty("status").GetString()), Is.EqualTo(new[] { "passed", "failed", "failed", "failed", "failed", "failed" }));
            Assert.That(tests[1].GetProperty("output").GetString(), Does.StartWith("FAIL: ").And.Contain("FAIL culled"), "the rubric items are in the output");
            Assert.That(tests[3].GetProperty("output").GetString(), Does.StartWith("TIMED OUT: "));
            Assert.That(tests[5].GetProperty("output").GetString(), Does.StartWith("UNCHANGED STARTER: "));
        });
    }

    /// <summary>
    /// The JUnit XML schema as test reporters use it: a testsuites root (name, tests, failures, errors, time) of testsuite
    /// elements (name, tests, failures, errors, skipped, time, timestamp, hostname, id, package) of testcase elements
    /// (name, classname, time, assertions) that hold at most one of failure, error or skipped (message, type, text),
    /// system-out and system-err; each suite's counts are its cases'.
    /// </summary>
    [Test]
    public void JUnitXmlHasTheDocumentedShape()
    {
        var problem = StudentResult.Of("dave", null, "no .dll in dave/", []);
        var root = XDocument.Parse(AutograderFormats.JUnit([EveryOutcome("alice"), EveryOutcome("bob"), problem])).Root!;
        Assert.That(root.Name.LocalName, Is.EqualTo("testsuites"));
        AssertAttributes(root, ["name", "tests", "failures", "errors", "time", "disabled"]);
        var suites = root.Elements().ToList();
        Assert.That(suites.Select(s => s.Name.LocalName), Has.All.EqualTo("testsuite"));
        foreach (var suite in suites)
        {
            AssertAttributes(suite, ["name", "tests", "failures", "errors", "skipped", "time", "timestamp", "hostname", "id", "package", "disabled"]);
            var cases = suite.Elements().ToList();
            Assert.That(cases.Select(c => c.Name.LocalName), Has.All.AnyOf("testcase", "properties", "system-out", "system-err"));
            foreach (var testcase in cases.Where(c => c.Name.LocalName == "testcase"))
            {
                AssertAttributes(testcase, ["name", "classname", "time", "assertions", "status"]);
                Assert.That(testcase.Attribute("name")?.Value, Is.Not.Empty);
                var verdicts = testcase.Elements().Where(e => e.Name.LocalName is "failure" or "error" or "skipped").ToList();
                Assert.That(verdicts, Has.Count.LessThanOrEqualTo(1));
                foreach (var v in verdicts) AssertAttributes(v, ["message", "type"]);
            }
            int Count(string kind) => cases.Count(c => c.Element(kind) != null);
            Assert.That(int.Parse(suite.Attribute("tests")!.Value, System.Globalization.CultureInfo.InvariantCulture), Is.EqualTo(cases.Count));
            Assert.That(int.Parse(suite.Attribute("failures")!.Value, System.Globalization.CultureInfo.InvariantCulture), Is.EqualTo(Count("failure")));
            Assert.That(int.Parse(suite.Attribute("errors")!.Value, System.Globalization.CultureInfo.InvariantCulture), Is.EqualTo(Count("error")));
        }
        var alice = suites[0];
        Assert.Multiple(() =>
        {
            Assert.That(suites.Select(s => s.Attribute("name")!.Value), Is.EqualTo(new[] { "alice", "bob", "dave" }));
            Assert.That(alice.Attribute("failures")!.Value, Is.EqualTo("3"), "a wrong picture, not submitted and an unchanged starter");
            Assert.That(alice.Attribute("errors")!.Value, Is.EqualTo("2"), "a crash and a timeout");
            string crash = alice.Elements("testcase").Single(c => c.Attribute("name")!.Value == "polygon-smooth").Element("error")!.Attribute("message")!.Value;
            Assert.That(crash, Does.Contain("=HYPERLINK"));
            Assert.That(crash.Contains('\u0001', StringComparison.Ordinal), Is.False, "a control character XML cannot hold is replaced");
            Assert.That(suites[2].Element("testcase")!.Element("error")!.Attribute("type")!.Value, Is.EqualTo("not-checked"));
            Assert.That(root.Attribute("tests")!.Value, Is.EqualTo("13"));
        });
    }

    [Test]
    public void MergeBuildsOneRosterFromSeveralStudentsResultFiles()
    {
        string artifacts = Fresh("merge-artifacts"), outDir = Path.Combine(Fresh("merge-out"), "roster");
        var alice = StudentResult.Of("alice", "Alice.dll", null, [Exercise("polygon-modes", Outcome.Pass, "ok"), Exercise("culling", Outcome.Pass, "ok")]);
        var bob = StudentResult.Of("bob", "Bob.dll", null, [Exercise("polygon-modes", Outcome.UnchangedStarter, "unchanged from the starter"), Exercise("culling", Outcome.Fail, "rubric 1/2")]);
        var carol = StudentResult.Of("=carol", "Carol.dll", null, [Exercise("polygon-modes", Outcome.Crashed, "threw"), Exercise("culling", Outcome.TimedOut, "timed out")]);
        var dave = StudentResult.Of("dave", null, "no .dll in dave/ (hand in the built assembly)", []);
        foreach (var (result, folder) in new[] { (bob, "bob/check-result"), (alice, "alice/check-result"), (carol, "c/deep/er"), (dave, "dave") })
        {
            string dir = Path.Combine(artifacts, folder);
            Directory.CreateDirectory(dir);
            result.Write(dir);
        }
        File.WriteAllText(Path.Combine(artifacts, "alice", "check-result", "index.html"), "<!doctype html>alice's report");

        var run = Cli.RunInProcess("check", "--merge", artifacts, "--out", outDir);
        Assert.That(run.ExitCode, Is.Zero, run.Stdout + run.Stderr);
        var csv = File.ReadAllLines(Path.Combine(outDir, "roster.csv"));
        string page = File.ReadAllText(Path.Combine(outDir, "index.html"));
        Assert.Multiple(() =>
        {
            Assert.That(run.Stdout, Does.Contain("4 result file(s) merged; 1 of 4 students passed every exercise"));
            Assert.That(csv, Is.EqualTo(new[]
            {
                "student,passed,polygon-modes,culling,problem",
                "'=carol,0,CRASHED,TIMED OUT,",
                "alice,2,PASS,PASS,",
                "bob,0,UNCHANGED STARTER,FAIL,",
                "dave,0,,,no .dll in dave/ (hand in the built assembly)",
            }), "students in name order, each outcome as the pages write it, a formula defused");
            Assert.That(page, Does.Contain("href=\"../../merge-artifacts/alice/check-result/index.html#culling\""), "a row links to the report beside its result");
            Assert.That(page, Does.Contain("data-outcome=\"UNCHANGED STARTER\"").And.Contain("data-outcome=\"CRASHED\"").And.Not.Contain("bob/check-result/index.html"));
            Assert.That(XDocument.Load(Path.Combine(outDir, "junit.xml")).Root!.Elements("testsuite").Count(), Is.EqualTo(4));
        });

        File.WriteAllText(Path.Combine(artifacts, "dave", StudentResult.FileName), bob.ToJson());
        var twice = Cli.RunInProcess("check", "--merge", artifacts, "--out", outDir);
        Assert.That(twice.ExitCode, Is.EqualTo(2));
        Assert.That(twice.Stderr, Does.Contain("a second result for bob"));
        Assert.That(Cli.RunInProcess("check", "--merge", artifacts, "--all").Stderr, Does.Contain("--merge builds the roster from result files alone"));
    }

    [Test]
    public void OneStudentsCheckWritesTheResultGradescopeAndJUnitFiles()
    {
        string report = Fresh("result-check"), gradescope = Path.Combine(report, "..", "result-check-gs.json"), junit = Path.Combine(report, "..", "result-check-junit.xml");
        string assembly = StudentAssemblies.Build("Mixed", StudentAssemblies.MixedSource);
        var run = Cli.RunInProcess("check", "polygon-modes", "vbo-cube", "--assembly", assembly, "--student", "Ann Example", "--out", report,
            "--gradescope", gradescope, "--junit", junit);
        Assert.That(run.ExitCode, Is.EqualTo(1), run.Stdout + run.Stderr);
        var result = StudentResult.Read(Path.Combine(report, StudentResult.FileName));
        string page = File.ReadAllText(Path.Combine(report, "index.html"));
        using var scores = JsonDocument.Parse(File.ReadAllText(gradescope));
        Assert.Multiple(() =>
        {
            Assert.That(result.Student, Is.EqualTo("Ann Example"));
            Assert.That(result.Exercises.Select(e => (e.Id, e.Outcome)), Is.EqualTo(new[] { ("polygon-modes", Outcome.Pass), ("vbo-cube", Outcome.NotSubmitted) }));
            Assert.That(page, Does.Contain("<title>Ann Example</title>").And.Contain("<h1>Ann Example</h1>"));
            Assert.That(page, Does.Contain("class=compare").And.Contain("type=range").And.Contain("flicker"), "student over reference with a slider and a flicker");
            Assert.That(page.IndexOf("id=\"polygon-modes\"", StringComparison.Ordinal), Is.LessThan(page.IndexOf("id=\"vbo-cube\"", StringComparison.Ordinal)));
            Assert.That(scores.RootElement.GetProperty("score").GetDouble(), Is.EqualTo(1));
            Assert.That(XDocument.Load(junit).Root!.Element("testsuite")!.Attribute("name")!.Value, Is.EqualTo("Ann Example"));
        });
    }

    static void AssertKeys(JsonElement element, string[] required, string[] optional)
    {
        Assert.That(element.ValueKind, Is.EqualTo(JsonValueKind.Object));
        var keys = element.EnumerateObject().Select(p => p.Name).ToList();
        Assert.That(required, Is.SubsetOf(keys), "required keys");
        Assert.That(keys, Is.SubsetOf(required.Concat(optional)), "only documented keys");
    }

    static void AssertAttributes(XElement element, string[] allowed) =>
        Assert.That(element.Attributes().Select(a => a.Name.LocalName), Is.SubsetOf(allowed), $"<{element.Name.LocalName}> has only documented attributes");

    static string Fresh(string name)
    {
        string folder = Path.Combine(TestContext.CurrentContext.WorkDirectory, name);
        if (Directory.Exists(folder)) Directory.Delete(folder, recursive: true);
        Directory.CreateDirectory(folder);
        return folder;
    }
}
