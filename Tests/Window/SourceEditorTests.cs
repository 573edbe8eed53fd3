using GameApplication;
using GameApplication.Overlay;
using GameApplication.WindowExtras;
using OpenTK.Input;

namespace Tests.Window;

/// <summary>
/// The scene's source on screen as path:line, and F10 opening it in the student's editor: a process of its own started
/// without a shell (the path is one argument however it is spelt) and not waited for; with no editor, a line saying
/// what to set. The editor here is a script that records its arguments.
/// </summary>
// The window test runs its scene in this process with the process's one texture and mesh manager: it runs alone.
[NonParallelizable]
public class SourceEditorTests
{
    [Test]
    public void EverySceneIsLocatedAtItsRenderOrItsClass()
    {
        var problems = new List<string>();
        int renders = 0;
        foreach (var scene in SceneCatalog.All)
        {
            var type = scene.Create().GetType();
            var source = SceneSource.Locate(type);
            if (source == null) { problems.Add($"{scene.Id}: not located"); continue; }
            string line = File.ReadAllLines(source.FullPath)[source.Line - 1];
            bool right = source.What == "Render" ? System.Text.RegularExpressions.Regex.IsMatch(line, @"\boverride\b.*\bvoid Render\(") : line.Contains($"class {type.Name}", StringComparison.Ordinal);
            if (!right) problems.Add($"{scene.Id}: {source} ({source.What}) is \"{line.Trim()}\"");
            if (source.What == "Render") renders++;
            Assert.That(source.ToString(), Does.Match(@"^[\w./-]+\.cs:\d+$"), "one word a terminal makes a link of");
        }
        Assert.That(problems, Is.Empty);
        Assert.That(renders, Is.GreaterThan(SceneCatalog.All.Count / 2), "most scenes draw in a Render of their own");
        Assert.That(SceneSource.Name(SceneSource.Locate(SceneCatalog.Find("primitives-sample").Create().GetType()), typeof(object)),
            Does.Match(@"^GameApplication/Chapters/C04_StatesAndPrimitives/Sample\.cs:\d+ \(its Render\)$"));
    }

    /// <summary>A folder of this test's own, and in it an editor script that waits for a file "go", then writes its arguments to "args", one a line.</summary>
    static (string Folder, string Script) FakeEditor(string name)
    {
        if (!OperatingSystem.IsLinux()) Assert.Ignore("the fake editor is a shell script");
        string folder = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"editor-{name}-{Environment.ProcessId}");
        if (Directory.Exists(folder)) Directory.Delete(folder, recursive: true);
        Directory.CreateDirectory(folder);
        string script = Path.Combine(folder, "fake-editor");
        File.WriteAllText(script, """
            #!/bin/sh
            dir=$(dirname "$0")
            i=0
            while [ ! -e "$dir/go" ] && [ $i -lt 400 ]; do sleep 0.05; i=$((i+1)); done
            [ -e "$dir/go" ] && : > "$dir/went-on-first"
            printf '%s\n' "$@" > "$dir/args.part" && mv "$dir/args.part" "$dir/args"
            """.Replace("\r", ""));
        if (OperatingSystem.IsLinux()) File.SetUnixFileMode(script, UnixFileMode.UserRead | UnixFileMode.UserWrite | UnixFileMode.UserExecute);
        return (folder, script);
    }

    /// <summary>The arguments the fake editor got, once it wrote them (after "go").</summary>
    static string[] ArgumentsOf(string folder)
    {
        File.WriteAllText(Path.Combine(folder, "go"), "");
        string args = Path.Combine(folder, "args");
        for (int i = 0; i < 600 && !File.Exists(args); i++) Thread.Sleep(50);
        Assert.That(File.Exists(args), Is.True, "the editor ran");
        Assert.That(File.Exists(Path.Combine(folder, "went-on-first")), Is.True,
            "the editor saw \"go\", written after Open returned: the window did not wait for the editor");
        return File.ReadAllLines(args);
    }

    [Test]
    public void TheEditorGetsThePathAsOneArgumentWithoutAShell()
    {
        var (folder, script) = FakeEditor("visual");
        // A file name a shell would run commands from.
        string file = Path.Combine(folder, "my scene; touch pwned $(touch pwned2) `touch pwned3`.cs");
        File.WriteAllText(file, "class Scene {}");
        var editor = new SourceEditor { Environment = v => v == "VISUAL" ? $"{script} -w" : v == "EDITOR" ? "/bin/false" : null };
        var notice = new OnScreenNotice();
        editor.Open(new SourceLocation("Scenes/my scene.cs", 42, "Render", file), notice);
        Assert.That(notice.Text, Is.EqualTo("opening Scenes/my scene.cs:42 in fake-editor"));
        Assert.That(ArgumentsOf(folder), Is.EqualTo(new[] { "-w", "+42", file }), "$VISUAL first, its own option kept, then +line and the file");
        Assert.That(Directory.GetFiles(folder, "pwned*"), Is.Empty, "nothing of the path ran");
    }

    [Test]
    public void EditorsAreToldTheLineTheirWayAndNoEditorSaysWhatToSet()
    {
        static string[] Command(string? visual, bool onPath = false) =>
            new SourceEditor { Environment = v => v == "VISUAL" ? visual : null, OnPath = _ => onPath }.Command("/r/A.cs", 7) is { } c
                ? [c.FileName, .. c.ArgumentList] : [];
        Assert.That(Command("code -w"), Is.EqualTo(new[] { "code", "-w", "--goto", "/r/A.cs:7" }));
        Assert.That(Command("subl"), Is.EqualTo(new[] { "subl", "/r/A.cs:7" }));
        Assert.That(Command("  nvim  "), Is.EqualTo(new[] { "nvim", "+7", "/r/A.cs" }));
        if (OperatingSystem.IsLinux())
        {
            Assert.That(Command(null, onPath: true), Is.EqualTo(new[] { "xdg-open", "/r/A.cs" }), "the platform's opener, where installed");
            Assert.That(Command("", onPath: false), Is.Empty);
            var notice = new OnScreenNotice();
            new SourceEditor { Environment = _ => null, OnPath = _ => false }.Open(new SourceLocation("A.cs", 7, "Render", "/r/A.cs"), notice);
            Assert.That(notice.Text, Is.EqualTo("F10: set $VISUAL or $EDITOR (e.g. export EDITOR=nano) to open A.cs:7"));
        }
    }

    [Test]
    public void F10InTheWindowOpensTheScenesRender()
    {
        var (folder, script) = FakeEditor("window");
        using var window = TestWindow.Open("primitives-sample");
        try
        {
            window.Editor = new SourceEditor { Environment = v => v == "EDITOR" ? script : null };
            var source = window.Navigator.Source!;
            Assert.That(window.Navigator.SourceName, Is.EqualTo($"{source} (its Render)"), "what the help shows");
            TestWindow.Tap(window, Key.F10);
            Assert.That(window.Notice.Text, Is.EqualTo($"opening {source} in fake-editor"), "said on screen");
            Assert.That(ArgumentsOf(folder), Is.EqualTo(new[] { $"+{source.Line}", source.FullPath }));
            Assert.That(File.ReadAllLines(source.FullPath)[source.Line - 1], Does.Contain("void Render("));
        }
        finally
        {
            window.StopScene();
        }
    }
}
