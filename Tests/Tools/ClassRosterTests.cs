using Tests.Support;

namespace Tests.Tools;

/// <summary>
/// <c>check --class DIR</c> on a made-up class: one student passes everything, one fails an exercise, one throws in one
/// and hangs in the other, one handed in no assembly. Nobody stops the others; the roster and its CSV say who did what.
/// </summary>
public class ClassRosterTests
{
    internal const string Usings = """
        using System.Threading;
        using GameFramework;
        using GameFramework.Exercises;
        using OpenTK.Graphics.OpenGL;
        using OpenTK.Input;
        """;

    internal static string Culling(bool toggles) => $$"""
        [Exercise("culling")]
        public class Winding : Game
        {
            bool clockwise;
            public override void Initialize() { GL.Enable(EnableCap.CullFace); GL.CullFace(CullFaceMode.Back); }
            public override void Update(float dTime) { if ({{(toggles ? "true" : "false")}} && Input.KeyPressed(Key.Space)) clockwise = !clockwise; }
            public override void Render()
            {
                GL.FrontFace(clockwise ? FrontFaceDirection.Cw : FrontFaceDirection.Ccw);
                GL.Begin(PrimitiveType.Triangles);
                GL.Vertex2(0.5f, 0.5f); GL.Vertex2(-0.5f, -0.5f); GL.Vertex2(0.5f, -0.5f);
                GL.End();
            }
        }
        """;

    internal const string Broken = """
        [Exercise("polygon-modes")]
        public class Throws : Game { public override void Initialize() => throw new System.InvalidOperationException("forgot the squares"); }

        [Exercise("culling")]
        public class Hangs : Game { public override void Update(float dTime) { while (true) Thread.Sleep(10); } } // a hang that leaves the CPU to the other tests (IsolationChecks has the spinning one)
        """;

    /// <summary>The class above, checked once per test run (the browser tests open the same pages).</summary>
    internal sealed record Checked(Support.Cli.Result Result, string OutDir);

    static readonly Lazy<Checked> Once = new(CheckTheClass);

    internal static Checked Roster => Once.Value;

    static Checked CheckTheClass()
    {
        string work = Path.Combine(TestContext.CurrentContext.WorkDirectory, "roster-test");
        if (Directory.Exists(work)) Directory.Delete(work, recursive: true);
        string classDir = Path.Combine(work, "class"), outDir = Path.Combine(work, "out");
        Directory.CreateDirectory(Path.Combine(classDir, "dave")); // handed in nothing
        foreach (var (student, source) in new[]
                 {
                     ("alice", StudentAssemblies.Squares + Culling(toggles: true)),
                     ("bob", StudentAssemblies.Squares + Culling(toggles: false)),
                     ("carol", Broken),
                 })
        {
            string dll = StudentAssemblies.Build($"Roster_{student}", Usings + $"\nnamespace {student};\n" + source);
            Directory.CreateDirectory(Path.Combine(classDir, student));
            File.Copy(dll, Path.Combine(classDir, student, Path.GetFileName(dll)));
        }
        // In this process: the checker's own work is the same here as in the program (the program itself is run by
        // CheckAllCliTests); the students still run in processes of their own. carol's hang costs the 3 s timeout:
        // each exercise's clock starts when its process reports it started, so start-up is not in it.
        return new(Support.Cli.RunInProcess("check", "polygon-modes", "culling", "--class", classDir, "--out", outDir, "--timeout", "3"), outDir);
    }

    [Test]
    public void EveryStudentIsCheckedAndTheRosterSaysWhoPassedWhat()
    {
        var (result, outDir) = Roster;
        Assert.That(result.ExitCode, Is.EqualTo(1), result.Stdout + result.Stderr);
        var csv = File.ReadAllLines(Path.Combine(outDir, "roster.csv"));
        Assert.Multiple(() =>
        {
            Assert.That(csv[0], Is.EqualTo("student,passed,polygon-modes,culling,problem"));
            Assert.That(csv[1], Is.EqualTo("alice,2,PASS,PASS,"));
            Assert.That(csv[2], Is.EqualTo("bob,1,PASS,FAIL,"));
            Assert.That(csv[3], Is.EqualTo("carol,0,CRASHED,TIMED OUT,"), "a throw and a hang are told apart from a wrong picture");
            Assert.That(csv[4], Does.StartWith("dave,0,,,").And.Contain("no .dll"));
            Assert.That(result.Stdout, Does.Contain("1 of 4 students passed every exercise"));
        });
        // Students are checked side by side, but each one's lines stand together, in roster order.
        var blocks = result.Stdout.Split("== ", StringSplitOptions.RemoveEmptyEntries).Select(b => b.Split('\n')[0].Trim()).ToArray();
        Assert.That(blocks, Is.EqualTo(new[] { "alice", "bob", "carol", "dave" }), result.Stdout);
        foreach (var student in new[] { "alice", "bob", "carol" })
        {
            string block = result.Stdout.Split("== ").Single(b => b.StartsWith(student, StringComparison.Ordinal));
            Assert.That(block, Does.Contain("polygon-modes").And.Contain("culling").And.Contain($"passed ({student})"), block);
        }
        string roster = File.ReadAllText(Path.Combine(outDir, "index.html"));
        Assert.That(roster, Does.Contain("href=\"alice/index.html#culling\">✓").And.Contain("href=\"bob/index.html#culling\">✗")
            .And.Contain("data-outcome=\"TIMED OUT\""));
        string carol = File.ReadAllText(Path.Combine(outDir, "carol", "summary.csv"));
        Assert.That(carol, Does.Contain("forgot the squares").And.Contain("timed out"), "carol's report says what happened");
        foreach (var student in new[] { "alice", "bob", "carol" })
            Assert.That(File.Exists(Path.Combine(outDir, student, "index.html")), Is.True, student);
        TestContext.AddTestAttachment(Path.Combine(outDir, "index.html"), "the roster page");
    }
}
