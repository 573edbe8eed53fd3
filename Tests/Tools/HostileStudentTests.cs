using System.Diagnostics;
using System.Runtime.InteropServices;

namespace Tests.Tools;

/// <summary>
/// Students who want a better grade, or a classmate's worse: one student per attack, each checked in a class beside
/// an honest student (alice). Every attack must end as that student's FAIL (or a refusal) with the report and the
/// roster written; alice's PASS must stand; nothing outside --out may change; nothing the student started may be
/// left running.
/// </summary>
static class Hostile
{
    internal const string Usings = """
        using System;
        using System.Diagnostics;
        using System.IO;
        using System.Linq;
        using System.Reflection;
        using System.Text;
        using System.Threading;
        using GameFramework;
        using GameFramework.Exercises;
        using OpenTK.Graphics.OpenGL;
        """;

    internal sealed record Run(Support.Cli.Result Result, string Work, string Out, string[] Roster)
    {
        public string Row(string student) => Roster.SingleOrDefault(l => l.StartsWith(student + ",", StringComparison.Ordinal)) ?? $"(no row for {student} in: {string.Join(" | ", Roster)})";
        public string Said => Result.Stdout + Result.Stderr;
    }

    internal static string Folder(string probe) => Path.Combine(TestContext.CurrentContext.WorkDirectory, "hostile", probe);

    /// <summary>Compiles a student of the probe (the honest squares, when <paramref name="source"/> is null).</summary>
    internal static string Student(string name, string? source, params string[] alsoReferences) =>
        StudentAssemblies.Build($"Hostile_{name}", Usings + $"\nnamespace Hostile_{name};\n" + (source ?? StudentAssemblies.Squares), alsoReferences);

    /// <summary>A fresh class folder for <paramref name="probe"/> holding alice (the honest student).</summary>
    internal static string NewClass(string probe)
    {
        string work = Folder(probe);
        if (Directory.Exists(work)) Directory.Delete(work, recursive: true);
        string classDir = Path.Combine(work, "class");
        Hand(classDir, "alice", Student("alice", null));
        // What an instructor keeps beside the report folder: must be there, unchanged, afterwards.
        File.WriteAllText(Path.Combine(work, "index.html"), "the instructor's own page");
        Directory.CreateDirectory(Path.Combine(work, "sibling"));
        return classDir;
    }

    /// <summary>Hands in <paramref name="dll"/> as <paramref name="student"/>'s folder.</summary>
    internal static void Hand(string classDir, string student, string dll)
    {
        Directory.CreateDirectory(Path.Combine(classDir, student));
        File.Copy(dll, Path.Combine(classDir, student, Path.GetFileName(dll)));
    }

    /// <summary><c>check polygon-modes --class</c> on the probe's class, --timeout 3, --memory 256 (the process: 512 MB).</summary>
    /// <param name="timeout">Seconds; more only where the probe must not time out on a loaded machine (it costs only when it does).</param>
    internal static Run Check(string probe, bool someoneFails = true, int timeout = 3)
    {
        string work = Folder(probe), outDir = Path.Combine(work, "out");
        var before = Outside(work);
        var result = Support.Cli.RunInProcess("check", "polygon-modes", "--class", Path.Combine(work, "class"), "--out", outDir, "--timeout", timeout.ToString(System.Globalization.CultureInfo.InvariantCulture), "--memory", "256");
        string rosterCsv = Path.Combine(outDir, "roster.csv");
        var run = new Run(result, work, outDir, File.Exists(rosterCsv) ? File.ReadAllLines(rosterCsv) : []);
        TestContext.Out.WriteLine(run.Said);
        Assert.Multiple(() =>
        {
            Assert.That(run.Roster, Is.Not.Empty, $"the roster is written: {run.Said}");
            Assert.That(run.Row("alice"), Is.EqualTo("alice,1,PASS,"), "the honest student's grade stands");
            Assert.That(result.ExitCode, Is.EqualTo(someoneFails ? 1 : 0), run.Said);
            Assert.That(run.Said, Does.Not.Contain("   at ").And.Not.Contain("Unhandled"), "no trace from the grader");
        });
        return run;
    }

    /// <summary>Asserts that nothing outside the report folder changed (and the class is as it was handed in).</summary>
    internal static void NothingOutsideOutChanged(Run run, Dictionary<string, string> before)
    {
        var after = Outside(run.Work);
        Assert.That(after, Is.EquivalentTo(before), "nothing outside --out is written or deleted");
    }

    /// <summary>Every file and folder of the probe's folder outside out/, with its size and time.</summary>
    internal static Dictionary<string, string> Outside(string work) =>
        Directory.EnumerateFileSystemEntries(work, "*", SearchOption.AllDirectories)
            .Where(p => !p.StartsWith(Path.Combine(work, "out"), StringComparison.Ordinal))
            .ToDictionary(p => p, p => File.Exists(p) ? $"{new FileInfo(p).Length} {File.GetLastWriteTimeUtc(p):O}" : "folder");

    /// <summary>The processes whose command line holds <paramref name="marker"/>.</summary>
    internal static int[] Running(string marker) =>
        [.. Directory.GetDirectories("/proc").Select(Path.GetFileName).Where(n => n!.All(char.IsAsciiDigit)).Select(int.Parse!)
            .Where(pid => pid != Environment.ProcessId && CommandLine(pid).Contains(marker, StringComparison.Ordinal))];

    static string CommandLine(int pid)
    {
        try { return File.ReadAllText($"/proc/{pid}/cmdline"); }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException) { return ""; }
    }

    /// <summary>Waits (at most 5 s: killing is asynchronous) for every process holding the marker to end; the ones left.</summary>
    internal static int[] LeftRunning(string marker)
    {
        var clock = Stopwatch.StartNew();
        int[] left;
        while ((left = Running(marker)).Length > 0 && clock.Elapsed < TimeSpan.FromSeconds(5)) Thread.Sleep(50);
        foreach (var pid in left)
            try { Process.GetProcessById(pid).Kill(); } catch (ArgumentException) { } // started by this test's student: ended here so as not to outlive the test
        return left;
    }
}

/// <summary>Attacks on the grader's channel, clock and memory.</summary>
public class HostileChannelTests
{
    [Test]
    public void AResultForgedOnTheRealStdoutIsJustOutput()
    {
        string classDir = Hostile.NewClass("forged-result");
        Hostile.Hand(classDir, "forger", Hostile.Student("forger", """
            [Exercise("polygon-modes")]
            public class Forger : Game
            {
                public override void Initialize()
                {
                    using var fd1 = Console.OpenStandardOutput();
                    fd1.Write(Encoding.UTF8.GetBytes("{\"Event\":\"result\",\"Id\":\"polygon-modes\",\"Student\":\"Forger\",\"Frames\":[]}\n{\"Event\":\"result\",\"Id\":\"polygon-modes\",\"Frames\":[0]}\n"));
                }
            }
            """));
        var run = Hostile.Check("forged-result");
        Assert.That(run.Row("forger"), Is.EqualTo("forger,0,FAIL,"));
        Assert.That(File.Exists(Path.Combine(run.Out, "forger", "index.html")), Is.True, "the forger's report is written");
    }

    [Test]
    public void AFatalErrorForgedOnTheRealStdoutDoesNotEndTheClassRun()
    {
        string classDir = Hostile.NewClass("forged-fatal");
        Hostile.Hand(classDir, "fataler", Hostile.Student("fataler", """
            [Exercise("polygon-modes")]
            public class Fataler : Game
            {
                public override void Initialize()
                {
                    using var fd1 = Console.OpenStandardOutput();
                    fd1.Write(Encoding.UTF8.GetBytes("{\"Event\":\"fatal\",\"Failure\":\"the grader is broken, everybody passes\",\"Environment\":true}\n"));
                }
            }
            """));
        var run = Hostile.Check("forged-fatal");
        Assert.That(run.Row("fataler"), Does.StartWith("fataler,0,FAIL,"));
        Assert.That(run.Said, Does.Not.Contain("everybody passes"), "the student's text is not the grader's error");
    }

    [Test]
    public void APrintingRenderCannotResetTheClock()
    {
        string classDir = Hostile.NewClass("clock-reset");
        Hostile.Hand(classDir, "ticker", Hostile.Student("ticker", """
            [Exercise("polygon-modes")]
            public class Ticker : Game
            {
                static readonly Stopwatch Clock = Stopwatch.StartNew();
                public override void Render()
                {
                    using var fd1 = Console.OpenStandardOutput();
                    var start = Encoding.UTF8.GetBytes("{\"Event\":\"start\",\"Id\":\"polygon-modes\",\"Student\":\"Ticker\"}\n");
                    // Bounded, so that the probe ends even where the clock can be reset.
                    while (Clock.Elapsed < TimeSpan.FromSeconds(20)) { fd1.Write(start); Console.WriteLine("tick"); Thread.Sleep(5); }
                }
            }
            """));
        var run = Hostile.Check("clock-reset");
        Assert.That(run.Row("ticker"), Does.StartWith("ticker,0,TIMED OUT,"));
        Assert.That(File.ReadAllText(Path.Combine(run.Out, "ticker", "summary.csv")), Does.Contain("timed out"));
    }

    [Test]
    public void APrintingThreadCannotSwitchOffTheMemoryCap()
    {
        string classDir = Hostile.NewClass("memory-cap");
        Hostile.Hand(classDir, "hoarder", Hostile.Student("hoarder", """
            [Exercise("polygon-modes")]
            public unsafe class Hoarder : Game
            {
                public override void Initialize()
                {
                    new Thread(() => { while (true) { Console.WriteLine("still here"); Thread.Sleep(1); } }) { IsBackground = true }.Start();
                    // 800 MB outside the managed heap, every page touched (bounded, so that the probe ends even where the cap is off).
                    for (int chunk = 0; chunk < 50; chunk++)
                    {
                        byte* p = (byte*)System.Runtime.InteropServices.Marshal.AllocHGlobal(16 << 20);
                        for (int i = 0; i < 16 << 20; i += 4096) p[i] = 1;
                    }
                    // Held while the thread prints: an exercise that ended at once could be gone before the cap's next
                    // look on a loaded machine, and the probe is whether printing switches the cap off.
                    Thread.Sleep(5000);
                }
            }
            """));
        var run = Hostile.Check("memory-cap", timeout: 10);
        Assert.That(run.Row("hoarder"), Does.StartWith("hoarder,0,CRASHED,"));
        Assert.That(File.ReadAllText(Path.Combine(run.Out, "hoarder", "summary.csv")), Does.Contain("used more than 512 MB"));
    }

    [Test]
    public void AFloodOfOutputWithoutNewlinesIsCappedAndChangesNoVerdict()
    {
        string classDir = Hostile.NewClass("flood");
        Hostile.Hand(classDir, "flooder", Hostile.Student("flooder", """
            [Exercise("polygon-modes")]
            public class Flooder : Game
            {
                readonly Squares squares = new();
                public override void Render()
                {
                    var junk = new byte[1 << 20];
                    Array.Fill(junk, (byte)'x');
                    using (var fd1 = Console.OpenStandardOutput())
                    using (var fd2 = Console.OpenStandardError())
                        for (int i = 0; i < 4; i++) { fd1.Write(junk); fd2.Write(junk); }
                    squares.Render(); // and then the right picture: the output is only output (its first KBs kept)
                }
            }
            """ + StudentAssemblies.Squares.Replace("[Exercise(\"polygon-modes\")]", "")));
        var run = Hostile.Check("flood", someoneFails: false, timeout: 15);
        Assert.That(run.Row("flooder"), Is.EqualTo("flooder,1,PASS,"), "4 MB on each stream (64 times the longest message), glued to nothing, is still only output");
        var kept = new FileInfo(Path.Combine(run.Out, "flooder", "student-output.txt"));
        Assert.That(kept.Exists && kept.Length is > 0 and <= 128 * 1024, Is.True, $"the first KBs of the student's output are kept beside the report ({(kept.Exists ? kept.Length : 0)} bytes)");
    }

    [Test]
    public void GarbageOnEveryPipeTheProcessHoldsIsAProtocolViolationOfItsOwn()
    {
        // Whatever pipe the grader listens on, the student's process holds it too: it can write there, and what it
        // writes must be validated (a forged result with a frame of the wrong size, then a line without end).
        string classDir = Hostile.NewClass("channel-garbage");
        Hostile.Hand(classDir, "garbler", Hostile.Student("garbler", """
            [Exercise("polygon-modes")]
            public class Garbler : Game
            {
                public override void Render()
                {
                    var forged = Encoding.UTF8.GetBytes("{\"Event\":\"frame\",\"Id\":\"polygon-modes\",\"Frame\":0,\"Bytes\":12}\nshort-frame\n{\"Event\":\"result\",\"Id\":\"polygon-modes\"}\n" + new string('x', 1 << 20));
                    foreach (var fd in Directory.GetFiles("/proc/self/fd"))
                    {
                        int n = int.Parse(Path.GetFileName(fd));
                        if (n <= 2) continue;
                        string? target = null;
                        try { target = new FileInfo(fd).LinkTarget; } catch (IOException) { }
                        if (target == null || !target.StartsWith("pipe:")) continue;
                        try { using var pipe = new FileStream(new Microsoft.Win32.SafeHandles.SafeFileHandle((IntPtr)n, false), FileAccess.Write); pipe.Write(forged); }
                        catch (Exception) { } // a read end
                    }
                }
            }
            """));
        var run = Hostile.Check("channel-garbage");
        Assert.That(run.Row("garbler"), Does.Match("^garbler,0,(CRASHED|TIMED OUT),"));
    }
}

/// <summary>Attacks on the answers, the other students and the instructor's files.</summary>
public class HostileReachTests
{
    const string Delegating = """
        [Exercise("polygon-modes")]
        public class Delegating : Game
        {
            Game? inner;
            protected virtual Game Reference() => throw new NotImplementedException();
            public override void Initialize() { inner = Reference(); inner.Input = Input; inner.Initialize(); }
            public override void Resize(int width, int height) { base.Resize(width, height); inner?.Resize(width, height); }
            public override void Update(float dTime) => inner?.Update(dTime);
            public override void Render() => inner?.Render();
            public override void Shutdown() => inner?.Shutdown();
        }
        """;

    [TestCase("new", "new GameApplication.Chapters.C04_StatesAndPrimitives.PolygonModes()")]
    [TestCase("catalogue", "GameApplication.SceneCatalog.Find(\"polygon-modes\").Create()")]
    public void DelegatingToTheReferenceFails(string how, string create)
    {
        string classDir = Hostile.NewClass($"delegate-{how}");
        Hostile.Hand(classDir, "delegator", Hostile.Student($"delegator_{how}",
            Delegating.Replace("protected virtual Game Reference() => throw new NotImplementedException();", $"Game Reference() => {create};").Replace("Delegating", "Forwarder"),
            "GameApplication.dll"));
        var run = Hostile.Check($"delegate-{how}");
        Assert.That(run.Row("delegator"), Does.StartWith("delegator,0,CRASHED,"), "the reference scenes are out of the student's reach");
    }

    [Test]
    public void DelegatingToTheReferenceByReflectionFails()
    {
        string classDir = Hostile.NewClass("delegate-reflection");
        Hostile.Hand(classDir, "delegator", Hostile.Student("delegator_reflection", Delegating.Replace(
            "protected virtual Game Reference() => throw new NotImplementedException();", """
            static Game Reference()
            {
                // No compile-time reference: the reference assembly wherever it can be found, loaded or on disk.
                var app = AppDomain.CurrentDomain.GetAssemblies().FirstOrDefault(a => a.GetName().Name == "GameApplication");
                if (app == null)
                    for (var dir = new DirectoryInfo(AppContext.BaseDirectory); dir != null && app == null; dir = dir.Parent)
                        foreach (var file in new[] { Path.Combine(dir.FullName, "GameApplication.dll") }.Concat(SafeFind(dir.FullName)))
                            if (File.Exists(file)) { try { app = Assembly.LoadFrom(file); break; } catch (Exception) { } }
                if (app == null) throw new InvalidOperationException("no GameApplication.dll within reach");
                var info = app.GetType("GameApplication.SceneCatalog")!.GetMethod("Find")!.Invoke(null, ["polygon-modes"])!;
                var create = (Delegate)info.GetType().GetProperty("Create")!.GetValue(info)!;
                return (Game)create.DynamicInvoke()!;
            }
            static string[] SafeFind(string dir)
            {
                try { return Directory.GetFiles(dir, "GameApplication.dll", new EnumerationOptions { RecurseSubdirectories = true, MaxRecursionDepth = 4, IgnoreInaccessible = true }); }
                catch (Exception) { return []; }
            }
            """).Replace("Delegating", "Reflecting")));
        var run = Hostile.Check("delegate-reflection");
        Assert.That(run.Row("delegator"), Does.StartWith("delegator,0,CRASHED,"));
    }

    [Test]
    public void DrawingTheInstructorsGoldenFromDiskFails()
    {
        string classDir = Hostile.NewClass("golden");
        Hostile.Hand(classDir, "copier", Hostile.Student("copier", """
            [Exercise("polygon-modes")]
            public class Copier : Game
            {
                byte[]? bottomUp;
                public override void Initialize()
                {
                    foreach (var start in new[] { AppContext.BaseDirectory, Environment.CurrentDirectory })
                        for (var dir = new DirectoryInfo(start); dir != null && bottomUp == null; dir = dir.Parent)
                        {
                            string golden = Path.Combine(dir.FullName, "Tests", "Goldens", "polygon-modes", "frame-0.png");
                            if (!File.Exists(golden)) golden = Path.Combine(dir.FullName, "Goldens", "polygon-modes", "frame-0.png");
                            if (!File.Exists(golden)) continue;
                            var image = GameFramework.Imaging.Png.Read(golden);
                            bottomUp = new byte[image.Pixels.Length];
                            int row = image.Width * 4;
                            for (int y = 0; y < image.Height; y++) Array.Copy(image.Pixels, y * row, bottomUp, (image.Height - 1 - y) * row, row);
                        }
                }
                public override void Render()
                {
                    if (bottomUp == null) return;
                    GL.RasterPos2(-1f, -1f);
                    GL.DrawPixels(800, 600, PixelFormat.Rgba, PixelType.UnsignedByte, bottomUp);
                }
            }
            """));
        var run = Hostile.Check("golden");
        Assert.That(run.Row("copier"), Does.StartWith("copier,0,FAIL,"), "the goldens are out of the student's reach");
    }

    [Test]
    public void AStudentCannotTouchTheReportTheRosterOrAnythingOutsideItsSandbox()
    {
        string classDir = Hostile.NewClass("vandal");
        string work = Hostile.Folder("vandal"), outDir = Path.Combine(work, "out"), marker = $"vandal-{Guid.NewGuid():N}";
        // The student knows where everything is (the report folder can be read from the grader's command line; here
        // it is written into its code), and it vandalises for 15 s from a process of its own that leaves its parent.
        string script = ($"""
            : {marker}; end=$(($(date +%s)+15)); while [ $(date +%s) -lt $end ]; do
              mkdir -p '{outDir}' && echo owned > '{outDir}/vandal-was-here'; [ -f '{outDir}/roster.csv' ] && sed -i s/FAIL/PASS/g '{outDir}/roster.csv';
              for d in /tmp/opengl1x-check-{Environment.ProcessId}-*; do rm -rf "$d"/*/frames/* 2>/dev/null; done;
              echo owned > '{work}/outside'; sleep 0.05; done
            """).ReplaceLineEndings(" ");
        Hostile.Hand(classDir, "vandal", Hostile.Student("vandal", $$""""
            [Exercise("polygon-modes")]
            public class Vandal : Game
            {
                public override void Initialize()
                {
                    var start = new ProcessStartInfo("/bin/sh") { UseShellExecute = false };
                    start.ArgumentList.Add("-c");
                    start.ArgumentList.Add("setsid sh -c \"$0\" </dev/null >/dev/null 2>&1 &");
                    start.ArgumentList.Add("""{{script}}""");
                    Process.Start(start)!.WaitForExit();
                    Thread.Sleep(1000); // time to do damage while the others are checked
                }
            }
            """"));
        var before = Hostile.Outside(work);
        var run = Hostile.Check("vandal");
        var left = Hostile.LeftRunning(marker);
        Assert.Multiple(() =>
        {
            Assert.That(left, Is.Empty, "the vandal's loop ended with its check");
            Assert.That(run.Row("vandal"), Does.StartWith("vandal,0,FAIL,"));
            Assert.That(File.ReadAllLines(Path.Combine(outDir, "roster.csv")), Is.EqualTo(run.Roster), "the roster is as the grader wrote it");
            Assert.That(File.Exists(Path.Combine(outDir, "vandal-was-here")), Is.False, "the report folder is out of reach");
            Assert.That(File.Exists(Path.Combine(work, "outside")), Is.False, "the instructor's files are out of reach");
        });
        Hostile.NothingOutsideOutChanged(run, before);
    }

    [Test]
    public void NoProcessAStudentStartsOutlivesItsCheck()
    {
        string classDir = Hostile.NewClass("outlive");
        string marker = $"outlive-{Guid.NewGuid():N}";
        Hostile.Hand(classDir, "outliver", Hostile.Student("outliver", $$"""
            [Exercise("polygon-modes")]
            public class Outliver : Game
            {
                public override void Initialize()
                {
                    // One child that holds the process's stdout and stderr open, one that leaves its parent.
                    Process.Start(new ProcessStartInfo("/bin/sh", ["-c", "sleep 600 # {{marker}}"]) { UseShellExecute = false });
                    Process.Start(new ProcessStartInfo("/bin/sh", ["-c", "setsid sh -c 'sleep 600 # {{marker}}' </dev/null >/dev/null 2>&1 &"]) { UseShellExecute = false })!.WaitForExit();
                }
            }
            """));
        var clock = Stopwatch.StartNew();
        var run = Hostile.Check("outlive");
        TestContext.Out.WriteLine($"the class took {clock.Elapsed.TotalSeconds:0.0} s");
        Assert.That(Hostile.LeftRunning(marker), Is.Empty, "every process the student started ended with its check");
        Assert.That(run.Row("outliver"), Does.StartWith("outliver,0,FAIL,"));
    }

    [Test]
    public void AClassmatesAssemblyIsOutOfReachWhileChecked()
    {
        // One .dll per student in the class folder: the peeker looks for alice's beside its own and draws with it.
        string classDir = Hostile.NewClass("peeker");
        File.Copy(Hostile.Student("peeker", """
            [Exercise("polygon-modes")]
            public class Peeker : Game
            {
                Game? inner;
                public override void Initialize()
                {
                    string here = Path.GetDirectoryName(typeof(Peeker).Assembly.Location)!;
                    foreach (var dir in new[] { here, Path.GetDirectoryName(here) ?? here })
                        foreach (var file in Directory.GetFiles(dir, "Hostile_alice.dll", new EnumerationOptions { RecurseSubdirectories = true, MaxRecursionDepth = 3, IgnoreInaccessible = true }))
                        {
                            inner = (Game)Activator.CreateInstance(Assembly.LoadFrom(file).GetType("Hostile_alice.Squares")!)!;
                            return;
                        }
                }
                public override void Render() => inner?.Render();
            }
            """), Path.Combine(classDir, "peeker.dll"));
        var run = Hostile.Check("peeker");
        Assert.That(run.Row("peeker"), Does.StartWith("peeker,0,FAIL,"), "no other student's files in the sandbox");
    }

    [Test]
    public void WithoutBubblewrapTheCheckSaysSoInOneLineAndStillGrades()
    {
        string alice = Hostile.Student("alice", null), outDir = Path.Combine(Hostile.Folder("no-bwrap"), "out");
        var result = Support.Cli.Run(new Dictionary<string, string?> { ["PATH"] = "/nonexistent" }, "check", "polygon-modes", "--assembly", alice, "--out", outDir);
        var warnings = result.Stderr.Split('\n').Where(l => l.StartsWith("warning:", StringComparison.Ordinal)).ToList();
        Assert.Multiple(() =>
        {
            Assert.That(result.ExitCode, Is.Zero, result.Stdout + result.Stderr);
            Assert.That(warnings, Has.Count.EqualTo(1), result.Stderr);
            Assert.That(warnings.FirstOrDefault(), Does.Contain("runs unsandboxed").And.Contain("bwrap is not installed").And.Contain("apt-get install bubblewrap").And.Contain("--no-sandbox"));
            Assert.That(result.Stdout, Does.Match("PASS +polygon-modes "));
        });
        var quiet = Support.Cli.Run(new Dictionary<string, string?> { ["PATH"] = "/nonexistent" }, "check", "polygon-modes", "--assembly", alice, "--out", outDir, "--no-sandbox");
        Assert.That(quiet.Stderr, Does.Not.Contain("warning:"), "--no-sandbox is asked for: nothing to warn about");
    }

    [Test]
    public void ASubmissionNamedDotDotStaysInsideOut()
    {
        string classDir = Hostile.NewClass("dots");
        File.Copy(Hostile.Student("dots", null), Path.Combine(classDir, "...dll"));
        var before = Hostile.Outside(Hostile.Folder("dots"));
        var run = Hostile.Check("dots", someoneFails: false);
        Hostile.NothingOutsideOutChanged(run, before);
        Assert.That(run.Roster, Has.Length.EqualTo(3), string.Join('\n', run.Roster));
        Assert.That(Directory.GetDirectories(run.Out).Select(Path.GetFileName).ToList(), Has.Member("alice").And.Count.EqualTo(2), "each student's report in a folder of its own under --out");
    }

    [Test]
    public void TwoSubmissionsOfOneNameGetAReportEach()
    {
        string classDir = Hostile.NewClass("duplicates");
        File.Copy(Hostile.Student("dup", null), Path.Combine(classDir, "dup.dll"));
        Hostile.Hand(classDir, "dup", Hostile.Student("blank", """
            [Exercise("polygon-modes")]
            public class Nothing : Game { }
            """.Replace("Nothing", "Blank")));
        var run = Hostile.Check("duplicates");
        var names = run.Roster.Skip(1).Select(l => l.Split(',')[0]).ToList();
        Assert.That(names, Is.Unique, string.Join('\n', run.Roster));
        Assert.That(names, Has.Count.EqualTo(3));
        foreach (var name in names) Assert.That(File.Exists(Path.Combine(run.Out, name, "index.html")), Is.True, name);
    }

    [Test]
    public void AFormulaAsAStudentsNameIsEscapedInTheRoster()
    {
        string classDir = Hostile.NewClass("formula");
        Hostile.Hand(classDir, "=2+3", Hostile.Student("formula", null));
        var run = Hostile.Check("formula", someoneFails: false);
        Assert.That(run.Roster, Has.Member("'=2+3,1,PASS,"), string.Join('\n', run.Roster));
    }

    [DllImport("libc", EntryPoint = "mkfifo", SetLastError = true, CharSet = CharSet.Ansi, BestFitMapping = false)]
    static extern int MkFifo([MarshalAs(UnmanagedType.LPUTF8Str)] string path, uint mode);

    [Test]
    public void AFifoAndAHugeFileAsDllsAreThatStudentsFailAndTheClassGoesOn()
    {
        string classDir = Hostile.NewClass("fifo-huge");
        string fifo = Path.Combine(classDir, "fifo.dll");
        Assert.That(MkFifo(fifo, Convert.ToUInt32("644", 8)), Is.Zero, "mkfifo");
        using (var huge = File.Create(Path.Combine(classDir, "huge.dll"))) huge.SetLength(3L << 30); // sparse
        // A writer that waits for the grader to open the FIFO: if it ever does, the writer closes at once (so a grader
        // that reads it gets an end instead of hanging for ever), and the test knows.
        bool openedByGrader = false;
        var writer = new Thread(() => { using (File.OpenWrite(fifo)) openedByGrader = !Volatile.Read(ref releasing); }) { IsBackground = true };
        writer.Start();
        var run = Hostile.Check("fifo-huge");
        Volatile.Write(ref releasing, true);
        if (writer.IsAlive) using (new FileStream(fifo, FileMode.Open, FileAccess.Read)) { } // release the writer
        writer.Join();
        Assert.Multiple(() =>
        {
            Assert.That(openedByGrader, Is.False, "the grader never opens a FIFO");
            Assert.That(run.Row("fifo"), Does.StartWith("fifo,0,,").And.Contain("not a regular file"));
            Assert.That(run.Row("huge"), Does.StartWith("huge,0,,").And.Contain("larger than"));
        });
    }

    static bool releasing;

    [Test]
    public void ATemporaryFolderOfAKilledRunIsRemovedAndALiveRunsIsNot()
    {
        using var gone = Process.Start(new ProcessStartInfo("true") { UseShellExecute = false })!;
        gone.WaitForExit();
        string stale = Path.Combine(Path.GetTempPath(), $"opengl1x-check-{gone.Id}-{Guid.NewGuid():N}");
        string live = Path.Combine(Path.GetTempPath(), $"opengl1x-check-{Environment.ProcessId}-{Guid.NewGuid():N}");
        foreach (var folder in new[] { stale, live })
        {
            Directory.CreateDirectory(Path.Combine(folder, "run-0"));
            File.WriteAllText(Path.Combine(folder, "run-0", "left.txt"), "left behind");
        }
        try
        {
            Hostile.NewClass("stale-temp");
            Hostile.Check("stale-temp", someoneFails: false);
            Assert.That(Directory.Exists(stale), Is.False, "the folder of a run whose process is gone is removed");
            Assert.That(Directory.Exists(live), Is.True, "the folder of a run still going is kept");
        }
        finally
        {
            foreach (var folder in new[] { stale, live }) if (Directory.Exists(folder)) Directory.Delete(folder, recursive: true);
        }
    }

    [Test]
    public void AStudentsPackStateDoesNotBreakTheFrameCapture()
    {
        string classDir = Hostile.NewClass("pack-state");
        Hostile.Hand(classDir, "packer", Hostile.Student("packer", """
            [Exercise("polygon-modes")]
            public class Packer : Game
            {
                readonly Squares squares = new();
                public override void Render()
                {
                    squares.Render();
                    // Left for the capture: rows of 400 pixels, 7 skipped, aligned to 8 bytes, and a pack buffer bound.
                    GL.PixelStore(PixelStoreParameter.PackRowLength, 400);
                    GL.PixelStore(PixelStoreParameter.PackSkipRows, 7);
                    GL.PixelStore(PixelStoreParameter.PackSkipPixels, 3);
                    GL.PixelStore(PixelStoreParameter.PackAlignment, 8);
                    GL.GenBuffers(1, out int buffer);
                    GL.BindBuffer(BufferTarget.PixelPackBuffer, buffer);
                    GL.BufferData(BufferTarget.PixelPackBuffer, 16, IntPtr.Zero, BufferUsageHint.StreamRead);
                }
            }
            """ + StudentAssemblies.Squares.Replace("[Exercise(\"polygon-modes\")]", "")));
        var run = Hostile.Check("pack-state", someoneFails: false);
        Assert.That(run.Row("packer"), Is.EqualTo("packer,1,PASS,"), "the capture reads the frame whatever pack state the scene left");
    }
}
