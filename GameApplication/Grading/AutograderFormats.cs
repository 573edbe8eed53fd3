using System.Globalization;
using System.Text.Json;
using System.Text.Json.Nodes;
using System.Xml.Linq;

namespace GameApplication.Grading;

/// <summary>
/// The result files autograders already read, written from <see cref="StudentResult"/>s: Gradescope's
/// <c>results.json</c> and JUnit XML (GitHub Actions test reporters, GitLab, Jenkins). docs/exercises.md shows both.
/// </summary>
public static class AutograderFormats
{
    /// <summary>
    /// Gradescope's results.json (its autograder specification, "Output format"): the submission's <c>score</c> and
    /// <c>max_score</c>, an <c>output</c> line, and one entry of <c>tests</c> per exercise with <c>name</c>, <c>number</c>,
    /// <c>score</c>, <c>max_score</c>, <c>status</c> ("passed"/"failed"), <c>output</c> and <c>visibility</c>. An exercise
    /// is worth one point, earned when it passes. Every test is "visible": the student sees what the report says.
    /// </summary>
    public static string Gradescope(StudentResult result)
    {
        var tests = new JsonArray();
        int number = 0;
        foreach (var e in result.Exercises)
        {
            number++;
            tests.Add(new JsonObject
            {
                ["name"] = $"{e.Id} ({e.Section} {e.Title})",
                ["number"] = number.ToString(CultureInfo.InvariantCulture),
                ["score"] = e.Passed ? 1.0 : 0.0,
                ["max_score"] = 1.0,
                ["status"] = e.Passed ? "passed" : "failed",
                ["output"] = $"{e.Outcome.Label()}: {e.Detail}" + RubricLines(e),
                ["visibility"] = "visible",
            });
        }
        var root = new JsonObject
        {
            ["score"] = (double)result.Passed,
            ["max_score"] = (double)result.Exercises.Count,
            ["output"] = result.Problem ?? $"{result.Student}: {result.Passed} of {result.Exercises.Count} exercise(s) pass.",
            ["visibility"] = "visible",
            ["stdout_visibility"] = "hidden",
            ["tests"] = tests,
        };
        return root.ToJsonString(new JsonSerializerOptions { WriteIndented = true }) + "\n";
    }

    /// <summary>The text without the characters XML 1.0 cannot hold (control characters, lone surrogates): a student's message may carry them.</summary>
    static string X(string text)
    {
        var kept = new System.Text.StringBuilder(text.Length);
        for (int i = 0; i < text.Length; i++)
        {
            if (char.IsHighSurrogate(text[i]) && i + 1 < text.Length && char.IsLowSurrogate(text[i + 1])) { kept.Append(text, i, 2); i++; }
            else if (System.Xml.XmlConvert.IsXmlChar(text[i])) kept.Append(text[i]);
            else kept.Append('?');
        }
        return kept.ToString();
    }

    static string RubricLines(ExerciseSummary e) =>
        e.Rubric == null ? "" : string.Concat(e.Rubric.Select(i => $"\n{(i.Passed ? "PASS" : "FAIL")} {i.Name}: {i.Rule} ({i.Detail})"));

    /// <summary>
    /// JUnit XML: <c>&lt;testsuites&gt;</c> with one <c>&lt;testsuite&gt;</c> per student (name, tests, failures, errors,
    /// skipped) and one <c>&lt;testcase name="exercise" classname="student"&gt;</c> per exercise. A wrong picture, a failed
    /// rubric item, no submission and an unchanged starter are a <c>&lt;failure&gt;</c>; a crash or a timeout an
    /// <c>&lt;error&gt;</c> (the test could not run to its verdict); a student who could not be checked at all is one
    /// testcase with an error.
    /// </summary>
    public static string JUnit(IReadOnlyList<StudentResult> results)
    {
        var suites = new XElement("testsuites", new XAttribute("name", "opengl1x check"));
        int allTests = 0, allFailures = 0, allErrors = 0;
        foreach (var student in results)
        {
            var suite = new XElement("testsuite", new XAttribute("name", X(student.Student)));
            int tests = 0, failures = 0, errors = 0;
            if (student.Problem != null)
            {
                suite.Add(new XElement("testcase", new XAttribute("name", "assembly"), new XAttribute("classname", X(student.Student)),
                    new XElement("error", new XAttribute("type", "not-checked"), new XAttribute("message", X(student.Problem)))));
                tests++; errors++;
            }
            foreach (var e in student.Exercises)
            {
                var testcase = new XElement("testcase", new XAttribute("name", X(e.Id)), new XAttribute("classname", X(student.Student)));
                tests++;
                string message = $"{e.Outcome.Label()}: {e.Detail}";
                switch (e.Outcome)
                {
                    case Outcome.Pass:
                        break;
                    case Outcome.Crashed or Outcome.TimedOut:
                        testcase.Add(new XElement("error", new XAttribute("type", e.Outcome.Code()), new XAttribute("message", X(message)), X(message + RubricLines(e))));
                        errors++;
                        break;
                    default:
                        testcase.Add(new XElement("failure", new XAttribute("type", e.Outcome.Code()), new XAttribute("message", X(message)), X(message + RubricLines(e))));
                        failures++;
                        break;
                }
                suite.Add(testcase);
            }
            suite.Add(new XAttribute("tests", tests), new XAttribute("failures", failures), new XAttribute("errors", errors), new XAttribute("skipped", 0));
            suites.Add(suite);
            allTests += tests; allFailures += failures; allErrors += errors;
        }
        suites.Add(new XAttribute("tests", allTests), new XAttribute("failures", allFailures), new XAttribute("errors", allErrors));
        return new XDocument(new XDeclaration("1.0", "utf-8", null), suites).Declaration + "\n" + suites + "\n";
    }
}
