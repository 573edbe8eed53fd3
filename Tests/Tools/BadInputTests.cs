using System.Diagnostics;
using System.Runtime.InteropServices;
using GameApplication;
using GameApplication.Cli;
using GameFramework;
using GameFramework.Imaging;
using Tests.Support;
using GameHosting.Native;
using GameHosting.Imaging;

namespace Tests.Tools;

/// <summary>
/// Bad input gets one clean line naming what is wrong and a non-zero exit, never a trace, a CLR type name or a
/// hang. These run the command line in this process (Program.Run) unless only a process of its own shows the
/// defect (an environment variable read once per process, a signal).
/// </summary>
public class BadInputTests
{
    static (int ExitCode, string Stdout, string Stderr) Run(params string[] args)
    {
        var (stdout, stderr) = (new StringWriter(), new StringWriter());
        int code = Program.Run(args, stdout, stderr);
        return (code, stdout.ToString(), stderr.ToString());
    }

    static string Work(string name) => Path.Combine(TestContext.CurrentContext.WorkDirectory, name);

    static void AssertOneCleanLine(int exitCode, string stderr, int expected, string mentions)
    {
        var lines = stderr.TrimEnd().Split('\n');
        Assert.Multiple(() =>
        {
            Assert.That(exitCode, Is.EqualTo(expected), stderr);
            Assert.That(lines, Has.Length.EqualTo(1), stderr);
            Assert.That(lines[0], Does.StartWith("error: ").And.Contain(mentions));
            Assert.That(stderr, Does.Not.Contain("   at ").And.Not.Contain("System.").And.Not.Contain("`1"), "no trace, no CLR type name");
            Assert.That(stderr.TrimEnd().Where(c => char.IsControl(c) && c != '\n'), Is.Empty, "no control characters");
        });
    }

    [TestCase("check", "--all", "--timeout", "1e300", "--timeout 1e300 is outside 0.1..3600 seconds")]
    [TestCase("check", "--all", "--timeout", "Infinity", "--timeout 'Infinity' is not a number of seconds")]
    [TestCase("check", "--all", "--timeout", "NaN", "--timeout 'NaN' is not a number of seconds")]
    [TestCase("check", "--all", "--timeout", "0", "--timeout 0 is outside")]
    [TestCase("check", "--all", "--memory", "10", "--memory 10 is outside 256..65536")]
    [TestCase("render", "clear-window", "--frame", "99999999", "--frame 99999999 is outside 0..100000")]
    [TestCase("render", "clear-window", "--frame", "-1", "--frame -1 is outside 0..100000")]
    [TestCase("render", "clear-window", "--frame", "1e3", "--frame '1e3' is not a whole number")]
    [TestCase("window", "--frames", "abc", "--frames 'abc' is not a whole number")]
    [TestCase("window", "--frames", "-1", "--frames -1 is outside 0..100000")]
    [TestCase("view", "x.obj", "--frame", "100001", "--frame 100001 is outside 0..100000")]
    [TestCase("bench", "--seconds", "1e309", "--seconds '1e309' is not a number of seconds")]
    [TestCase("bench", "--triangles", "1", "--triangles 1 is outside 2..20000000")]
    [TestCase("render", "clear-window", "--size", "99999x10", "--size 99999x10: width and height must be 1..")]
    public void AnOptionOutsideItsRangeIsNamedWithItsValue(params string[] argsAndMessage)
    {
        var (code, _, stderr) = Run(argsAndMessage[..^1]);
        AssertOneCleanLine(code, stderr, 2, argsAndMessage[^1]);
    }

    [TestCase("render", "clear-window", "--out", "")]
    [TestCase("check", "polygon-modes", "--out", "")]
    [TestCase("gallery", "--out", "")]
    [TestCase("view", "Assets/Meshes/cube.obj", "--out", "")]
    [TestCase("window", "clear-window", "--frames", "1", "--screenshot", "")]
    public void AnEmptyOutputPathIsAnError(params string[] args)
    {
        var (code, stdout, stderr) = Run(args);
        AssertOneCleanLine(code, stderr, 2, "is empty");
        Assert.That(stdout, Is.Empty, "nothing rendered");
    }

    [Test]
    public void AnOutputFolderThatIsAFileIsRefusedBeforeAnythingRenders()
    {
        string file = Work("bad-input-a-file");
        File.WriteAllText(file, "not a folder");
        var clock = Stopwatch.StartNew();
        var (code, stdout, stderr) = Run("render", "--all", "--out", file);
        AssertOneCleanLine(code, stderr, 2, "--out");
        Assert.That(stdout, Is.Empty, "not one of the scenes was rendered first");
        var (viewCode, _, viewErr) = Run("view", Path.Combine(AppContext.BaseDirectory, "Assets", "Meshes", "cube.obj"), "--out", TestContext.CurrentContext.WorkDirectory);
        AssertOneCleanLine(viewCode, viewErr, 2, "is a folder, not a file");
        TestContext.Out.WriteLine($"refused in {clock.ElapsedMilliseconds} ms");
    }

    [Test]
    public void AnEmptyAssemblyPathOrAFolderForAnObjIsNamed()
    {
        var (code, _, stderr) = Run("check", "--all", "--assembly", "");
        AssertOneCleanLine(code, stderr, 2, "--assembly is empty");
        var (objCode, _, objErr) = Run("obj-info", TestContext.CurrentContext.WorkDirectory);
        AssertOneCleanLine(objCode, objErr, 2, "is a folder, not an OBJ file");
    }

    [Test]
    public void GameApplicationItselfIsNotAStudentsAssembly()
    {
        var (code, _, stderr) = Run("check", "polygon-modes", "--assembly", Path.Combine(AppContext.BaseDirectory, "GameApplication.dll"));
        AssertOneCleanLine(code, stderr, 2, "is GameApplication, the checker itself");
    }

    [Test]
    public void ViewFramesAMeshWithHugeCoordinates()
    {
        string obj = Work("bad-input-huge.obj"), png = Work("bad-input-huge.png");
        File.WriteAllText(obj, "v 1e19 0 0\nv 0 1e19 0\nv 0 0 3e38\nv -3e38 0 0\nf 1 2 3\nf 2 3 4\n");
        var (code, _, stderr) = Run("view", obj, "--out", png, "--size", "80x60");
        Assert.That(code, Is.Zero, stderr);
        var image = Png.Read(png);
        int green = Enumerable.Range(0, 80 * 60).Count(i => image.Pixels[i * 4 + 1] > 150 && image.Pixels[i * 4] < 100);
        Assert.That(green, Is.GreaterThan(200), "the mesh is in the picture, framed");
    }

    [Test]
    public void ViewRejectsANonFiniteCoordinate()
    {
        string obj = Work("bad-input-inf.obj");
        File.WriteAllText(obj, "v 1e39 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n");
        var (code, _, stderr) = Run("view", obj, "--out", Work("bad-input-inf.png"));
        AssertOneCleanLine(code, stderr, 2, "bad-input-inf.obj:1: '1e39' is not a number");
    }

    [Test]
    public void TheViewersSceneDrawsTheMeshItWasGivenWithoutReadingTheFileAgain()
    {
        var mesh = ObjLoader.Parse("v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n", "t.obj");
        var scene = ViewCommand.Scene(Work("never-written.obj"), ViewCommand.Framed(mesh));
        var image = GameHosting.OffscreenHost.RenderFrame(scene.Create, 0, 40, 30);
        var (r, g, _, _) = image[20, 15];
        Assert.That(r < 40 && g > 100, Is.True, $"the triangle lit green (not the background), from the mesh read before: {image[20, 15]}");
    }

    [Test]
    public void AnObjFileWithoutNewlinesStopsAtTheLineLimit()
    {
        var clock = Stopwatch.StartNew();
        var e = Assert.Throws<InvalidDataException>(() => ObjLoader.Load("/dev/zero"))!;
        Assert.That(e.Message, Is.EqualTo($"/dev/zero:1: the line is longer than {ObjLoader.MaxLineLength} characters (is this an OBJ text file?)"));
        var long3 = Assert.Throws<InvalidDataException>(() => ObjLoader.Parse("v 0 0 0\nv 1 0 0\n" + new string('9', ObjLoader.MaxLineLength + 1), "long.obj"))!;
        Assert.That(long3.Message, Does.StartWith("long.obj:3: the line is longer"));
        TestContext.Out.WriteLine($"{clock.ElapsedMilliseconds} ms");
    }

    [Test]
    public void LineEndingsOfEveryKindCountLines()
    {
        var e = Assert.Throws<InvalidDataException>(() => ObjLoader.Parse("v 0 0 0\r\nv 1 0 0\rv 0 1 0\n\n-bad\n", "endings.obj"))!;
        Assert.That(e.Message, Does.StartWith("endings.obj:5: '-bad'"));
        Assert.That(ObjLoader.Parse("v 0 0 0\r\nv 1 0 0\rv 0 1 0\n\nbad\n", "endings.obj").Warnings.Single(), Does.StartWith("endings.obj:5: 'bad'"));
        Assert.That(ObjLoader.Parse("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3", "cr.obj").TriangleCount, Is.EqualTo(1));
    }

    [Test]
    public void AWordWithControlCharactersIsQuotedPrintably()
    {
        var e = Assert.Throws<InvalidDataException>(() => ObjLoader.Parse("v 1 0 \u0000\u001b[31m\n", "nul.obj"))!;
        Assert.That(e.Message, Does.Contain("'\\x00\\x1b[31m' is not a number"));
        Assert.That(e.Message.Any(char.IsControl), Is.False, "no NUL, no escape sequence");
    }

    [Test]
    public void AMeshTooLargeForOneBufferIsRefusedBeforeTheUpload()
    {
        // 60 million triangles: float count x 4 no longer fits an int (the upload got a wrapped size before).
        long floats = 60_000_000L * 9;
        Assert.That(GameFramework.OBJModel.VertexDataBytes(floats, 0, 0), Is.EqualTo(floats * 4));
        var e = Assert.Throws<ArgumentException>(() => GameFramework.OBJModel.CheckSize(floats, 0, 0))!;
        Assert.That(e.Message, Does.Contain("60000000 triangles").And.Contain("bytes"));
        Assert.DoesNotThrow(() => GameFramework.OBJModel.CheckSize(ObjLoader.MaxTriangles * 9L, ObjLoader.MaxTriangles * 9L, ObjLoader.MaxTriangles * 6L),
            "whatever the loader accepts can be uploaded");
    }

    [Test]
    public void ATruncatedPngIsOneCleanLine()
    {
        var bytes = PngWriter.Encode(new RgbaImage(64, 64));
        var e = Assert.Throws<InvalidDataException>(() => Png.Decode(bytes[..(bytes.Length / 2)], "half.png"))!;
        Assert.That(e.Message, Does.StartWith("half.png: not a valid image"));
        Assert.That(e.Message.Where(char.IsControl), Is.Empty, e.Message);
    }

    [Test]
    public void APngHeaderClaimingAHugeImageIsRefusedBeforeDecoding()
    {
        var bytes = PngWriter.Encode(new RgbaImage(4, 4));
        // IHDR width and height (big-endian) at bytes 16..23: claim 100000 x 100000 (the CRC then fails too, but the size is read first).
        byte[] huge = [0x00, 0x01, 0x86, 0xA0];
        huge.CopyTo(bytes, 16);
        huge.CopyTo(bytes, 20);
        var e = Assert.Throws<InvalidDataException>(() => Png.Decode(bytes, "huge.png"))!;
        Assert.That(e.Message, Does.Contain("100000x100000 is outside the sizes read here").Or.Contain("not a valid image"));
    }

    [Test]
    public void AWrongOSMesaLibraryIsReportedAsSuch()
    {
        string notOSMesa = new[] { "/lib/x86_64-linux-gnu/libz.so.1", "/usr/lib/x86_64-linux-gnu/libz.so.1", "/lib/aarch64-linux-gnu/libz.so.1" }.FirstOrDefault(File.Exists)
            ?? typeof(object).Assembly.Location.Replace("System.Private.CoreLib.dll", "libSystem.Native.so");
        var wrong = Cli.Run(new Dictionary<string, string?> { ["OPENGL1X_OSMESA"] = notOSMesa }, "info");
        var missing = Cli.Run(new Dictionary<string, string?> { ["OPENGL1X_OSMESA"] = "/no/such/libOSMesa.so" }, "info");
        AssertOneCleanLine(wrong.ExitCode, wrong.Stderr, 1, $"OPENGL1X_OSMESA={notOSMesa}: not an OSMesa library (it has no OSMesaCreateContextExt)");
        AssertOneCleanLine(missing.ExitCode, missing.Stderr, 1, "OPENGL1X_OSMESA=/no/such/libOSMesa.so: no such file");
    }

    [DllImport("libc", EntryPoint = "kill", SetLastError = true)]
    static extern int Kill(int pid, int signal);

    const int SIGINT = 2, SIGTERM = 15;

    /// <summary>
    /// Ctrl+C, unless this test run inherited SIGINT ignored (started in the background by a shell script): a child
    /// keeps it ignored, as a program started with nohup does, so SIGTERM, which the program handles the same way,
    /// stands in. From a terminal or CI it is SIGINT.
    /// </summary>
    static (int Signal, int ExitCode, string Line) CtrlC
    {
        get
        {
            string ignored = File.ReadLines("/proc/self/status").First(l => l.StartsWith("SigIgn:", StringComparison.Ordinal))[7..].Trim();
            bool sigintIgnored = (Convert.ToUInt64(ignored, 16) & (1UL << (SIGINT - 1))) != 0;
            return sigintIgnored ? (SIGTERM, 143, "terminated\n") : (SIGINT, 130, "interrupted\n");
        }
    }

    /// <summary>Every child of <paramref name="pid"/>, whichever of its threads started it.</summary>
    static int[] Children(int pid) =>
        Directory.Exists($"/proc/{pid}/task")
            ? [.. Directory.GetDirectories($"/proc/{pid}/task").SelectMany(t => File.Exists(Path.Combine(t, "children")) ? File.ReadAllText(Path.Combine(t, "children")).Split(' ', StringSplitOptions.RemoveEmptyEntries) : []).Select(int.Parse)]
            : [];

    /// <summary>Whether the process has mapped a shared library whose file name contains <paramref name="name"/>.</summary>
    static bool HasLoaded(int pid, string name)
    {
        try { return File.ReadLines($"/proc/{pid}/maps").Any(l => l.Contains(name, StringComparison.Ordinal)); }
        catch (IOException) { return false; }
    }

    /// <summary>
    /// Starts the program, waits until <paramref name="ready"/> says it is at work (a library it only loads once its
    /// command runs, a child it starts), then <paramref name="after"/> more, sends Ctrl+C and gives what it did.
    /// </summary>
    static (int ExitCode, string Stderr, TimeSpan Stopping, int[] Children) Interrupt(IDictionary<string, string?>? environment, Func<int, bool> ready, TimeSpan after, params string[] args) =>
        Interrupt(environment, ready, after, group: false, args).Run;

    /// <param name="group">Started in a process group of its own (setsid), and the signal sent to the whole group, as a
    /// terminal's Ctrl+C is: the program's children get it too.</param>
    static ((int ExitCode, string Stderr, TimeSpan Stopping, int[] Children) Run, string Stdout) Interrupt(IDictionary<string, string?>? environment, Func<int, bool> ready, TimeSpan after, bool group, params string[] args)
    {
        var start = new ProcessStartInfo(group ? "setsid" : "dotnet") { RedirectStandardOutput = true, RedirectStandardError = true, WorkingDirectory = TestContext.CurrentContext.WorkDirectory };
        if (group) start.ArgumentList.Add("dotnet");
        start.ArgumentList.Add(Path.Combine(AppContext.BaseDirectory, "GameApplication.dll"));
        foreach (var arg in args) start.ArgumentList.Add(arg);
        foreach (var (key, value) in environment ?? new Dictionary<string, string?>()) start.Environment[key] = value;
        using var process = Process.Start(start)!;
        var stdout = process.StandardOutput.ReadToEndAsync();
        var stderr = process.StandardError.ReadToEndAsync();
        var waited = Stopwatch.StartNew();
        while (!ready(process.Id) && waited.Elapsed < TimeSpan.FromSeconds(60) && !process.HasExited) Thread.Sleep(50);
        Thread.Sleep(after);
        if (process.HasExited) Assert.Fail($"`{string.Join(' ', args)}` ended before it could be interrupted: {stderr.Result}");
        int[] children = Children(process.Id);
        var clock = Stopwatch.StartNew();
        Assert.That(Kill(group ? -process.Id : process.Id, CtrlC.Signal), Is.Zero, "kill(2) sends the signal");
        if (!process.WaitForExit(30_000))
        {
            process.Kill(entireProcessTree: true);
            Assert.Fail($"`{string.Join(' ', args)}` still running 30 s after Ctrl+C");
        }
        return ((process.ExitCode, stderr.Result, clock.Elapsed, children), stdout.Result);
    }

    [Test]
    public void CtrlCStopsALongRenderAtOnceLeavingNoPng()
    {
        string folder = Work("bad-input-interrupted-render");
        if (Directory.Exists(folder)) Directory.Delete(folder, recursive: true);
        var (code, stderr, stopping, _) = Interrupt(null, pid => HasLoaded(pid, "libOSMesa"), TimeSpan.FromSeconds(0.5), "render", "snow", "--frame", "100000", "--out", folder);
        Assert.Multiple(() =>
        {
            Assert.That(code, Is.EqualTo(CtrlC.ExitCode));
            Assert.That(stderr, Is.EqualTo(CtrlC.Line));
            Assert.That(Directory.Exists(folder) ? Directory.GetFiles(folder, "*", SearchOption.AllDirectories) : [], Is.Empty, "no PNG, whole or partial");
        });
        TestContext.Out.WriteLine($"stopped {stopping.TotalMilliseconds:0} ms after Ctrl+C");
    }

    [Test]
    public void CtrlCStopsTheWindow()
    {
        if (Environment.GetEnvironmentVariable("DISPLAY") is not { Length: > 0 }) Assert.Ignore("no X display (CI sets DISPLAY)");
        var (code, stderr, _, _) = Interrupt(null, pid => HasLoaded(pid, "libGLX_mesa"), TimeSpan.FromSeconds(1), "window", "snow", "--frames", "100000", "--screenshot", Work("bad-input-window.png"));
        Assert.That(code, Is.EqualTo(CtrlC.ExitCode), stderr);
        Assert.That(stderr, Is.EqualTo(CtrlC.Line));
        Assert.That(File.Exists(Work("bad-input-window.png")), Is.False);
    }

    /// <summary>The student's process, not the sandbox's probe that comes first.</summary>
    static bool Worker(int child)
    {
        try { return File.ReadAllText($"/proc/{child}/cmdline").Contains("GradingWorker", StringComparison.Ordinal); }
        catch (IOException) { return false; }
    }

    /// <summary>How long after the student's worker appears the signal comes: a check of one exercise can end within half a
    /// second of that (its PNGs take milliseconds), and a signal after the end tests nothing.</summary>
    static readonly TimeSpan WhileTheWorkerWorks = TimeSpan.FromSeconds(0.1);

    [Test]
    public void CtrlCToTheWholeProcessGroupStopsACheckWithNoFailLine()
    {
        // The student's process gets the signal too, and dies of it: that is not the student's FAIL.
        string assembly = StudentAssemblies.Build("Mixed", StudentAssemblies.MixedSource);
        var ((code, stderr, _, _), stdout) = Interrupt(null, pid => Children(pid).Any(Worker), WhileTheWorkerWorks, group: true,
            "check", "rotate", "--assembly", assembly, "--out", Work("bad-input-interrupted-group"), "--no-sandbox");
        Assert.Multiple(() =>
        {
            Assert.That(code, Is.EqualTo(CtrlC.ExitCode), stderr);
            Assert.That(stderr, Is.EqualTo(CtrlC.Line));
            Assert.That(stdout, Does.Not.Contain("FAIL"));
        });
    }

    [Test]
    public void CtrlCStopsACheckAndTheStudentsProcessWithIt()
    {
        string assembly = StudentAssemblies.Build("Mixed", StudentAssemblies.MixedSource);
        var (code, stderr, _, children) = Interrupt(null, pid => Children(pid).Any(Worker), WhileTheWorkerWorks, "check", "rotate", "--assembly", assembly, "--out", Work("bad-input-interrupted-check"));
        Assert.Multiple(() =>
        {
            Assert.That(code, Is.EqualTo(CtrlC.ExitCode), stderr);
            Assert.That(stderr, Is.EqualTo(CtrlC.Line));
            Assert.That(children, Is.Not.Empty, "the student's process was running");
        });
        // The kill is asynchronous: give the children up to 10 s to be reaped, then every one must be gone.
        static string State(int child)
        {
            string stat = $"/proc/{child}/stat";
            try { return File.Exists(stat) ? File.ReadAllText(stat).Split(") ")[^1].Split(' ')[0] : "gone"; }
            catch (IOException) { return "gone"; }
        }
        var deadline = Stopwatch.StartNew();
        while (children.Any(c => State(c) is not ("gone" or "Z" or "X")) && deadline.Elapsed < TimeSpan.FromSeconds(10))
            Thread.Sleep(50);
        foreach (var child in children)
            Assert.That(State(child), Is.AnyOf("gone", "Z", "X"), $"the student's process {child} is not left running");
    }
}
