using System.Diagnostics;
using System.Globalization;
using GameApplication;

namespace Tests.Window;

/// <summary>
/// The window's title names the scene and follows every switch: read from the X server as a desktop reads it
/// (_NET_WM_NAME in UTF-8, and WM_NAME), with the keys typed by xdotool as a keyboard would.
/// OpenTK 2.0's SDL2 backend left _NET_WM_NAME at "Game Name"; the toolkit is pinned to X11, and the window
/// sets _NET_WM_NAME itself (GameApplication/X11WindowTitle.cs).
/// </summary>
public class WindowTitleTests
{
    const string First = "errors-and-hints"; // a scene no other window test opens, so its title finds our window

    [Test]
    public void TheTitleFollowsEverySceneSwitch()
    {
        if (string.IsNullOrEmpty(Environment.GetEnvironmentVariable("DISPLAY")))
            Assert.Ignore("no X display (DISPLAY is not set): the window test runs under Xvfb, as .ci/run does");
        if (Tool("xdotool") == null || Tool("xprop") == null)
            Assert.Ignore("xdotool and xprop (x11-utils) are not installed (`apt-get install xdotool x11-utils`, as .ci/run does)");
        var all = SceneCatalog.All;
        int index = SceneCatalog.IndexOf(all.Single(s => s.Id == First));
        var start = new ProcessStartInfo("dotnet") { RedirectStandardOutput = true, RedirectStandardError = true, WorkingDirectory = TestContext.CurrentContext.WorkDirectory };
        start.ArgumentList.Add(Path.Combine(AppContext.BaseDirectory, "GameApplication.dll"));
        start.ArgumentList.Add("window");
        start.ArgumentList.Add(First);
        start.Environment.Remove("XDG_RUNTIME_DIR");
        using var app = Process.Start(start)!;
        var stderr = app.StandardError.ReadToEndAsync();
        _ = app.StandardOutput.ReadToEndAsync();
        try
        {
            var scene = all[index];
            string window = WaitFor(() => Run("xdotool", "search", "--name", $"^{scene.Section.Replace(".", "\\.", StringComparison.Ordinal)} ").Split('\n')[0].Trim(), id => id.Length > 0, "the window");
            AssertTitle(window, index);
            // PageDown, PageDown, PageUp, Ctrl+PageDown (the next chapter's first scene), one at a time.
            foreach (var (key, ctrl, next) in new (string, bool, Func<int, int>)[] { ("Next", false, i => i + 1), ("Next", false, i => i + 1), ("Prior", false, i => i - 1), ("Next", true, NextChapter) })
            {
                index = next(index);
                // Through XTEST to the focused window, as a keyboard types: OpenTK takes a key sent to the window
                // (XSendEvent) as released again when the server says it is up. Control is held over a few of the
                // window's 1/60 s ticks, as a hand holds it.
                Run("xdotool", "windowfocus", window);
                if (ctrl) { Run("xdotool", "keydown", "Control_L"); Thread.Sleep(250); }
                Run("xdotool", "key", key);
                if (ctrl) { Thread.Sleep(250); Run("xdotool", "keyup", "Control_L"); }
                AssertTitle(window, index);
            }
            Run("xdotool", "windowfocus", window);
            Run("xdotool", "key", "Escape");
            Assert.That(app.WaitForExit(30_000), Is.True, "Escape closes the window");
            Assert.That(app.ExitCode, Is.Zero, stderr.Result);
            Assert.That(stderr.Result, Is.Empty, "nothing on stderr (SDL2 would print an XDG_RUNTIME_DIR line)");
        }
        finally
        {
            if (!app.HasExited) app.Kill(entireProcessTree: true);
        }
    }

    static int NextChapter(int i)
    {
        var all = SceneCatalog.All;
        int j = i;
        while (all[j].Chapter == all[i].Chapter) j++;
        return j;
    }

    static void AssertTitle(string window, int index)
    {
        var scene = SceneCatalog.All[index];
        string position = string.Create(CultureInfo.InvariantCulture, $"({index + 1}/{SceneCatalog.All.Count})");
        string expected = $"{scene.Section} {scene.SectionTitle} — {scene.Title} {position}";
        string net = WaitFor(() => Unescape(Run("xprop", "-id", window, "-notype", "_NET_WM_NAME")), p => p.Contains(position, StringComparison.Ordinal), $"_NET_WM_NAME with {position}");
        Assert.That(net, Does.Contain($"\"{expected}"), "_NET_WM_NAME, UTF-8");
        // WM_NAME is OpenTK's XStoreName: the same bytes, which xprop shows escaped where they are not Latin-1.
        string wm = Run("xprop", "-id", window, "-notype", "WM_NAME");
        Assert.That(wm, Does.Contain($"\"{scene.Section} {scene.SectionTitle} ").And.Contain($"{scene.Title} {position}"), "WM_NAME");
    }

    /// <summary>xprop's output as text: in a locale it cannot print UTF-8 in (CI's de_DE may not be generated) it writes bytes as \ooo.</summary>
    static string Unescape(string printed)
    {
        var bytes = new List<byte>();
        for (int i = 0; i < printed.Length; i++)
        {
            if (printed[i] == '\\' && i + 3 < printed.Length && printed.AsSpan(i + 1, 3).ToString().All(c => c is >= '0' and <= '7'))
            {
                bytes.Add((byte)Convert.ToInt32(printed.Substring(i + 1, 3), 8));
                i += 3;
            }
            else bytes.AddRange(System.Text.Encoding.UTF8.GetBytes(printed[i].ToString()));
        }
        return System.Text.Encoding.UTF8.GetString(bytes.ToArray());
    }

    static string WaitFor(Func<string> read, Func<string, bool> done, string what)
    {
        var clock = Stopwatch.StartNew();
        string value = "";
        while (clock.Elapsed < TimeSpan.FromSeconds(60))
        {
            value = read();
            if (done(value)) return value;
            Thread.Sleep(100);
        }
        Assert.Fail($"no {what} within 60 s; last read: {value}");
        return value;
    }

    static string? Tool(string name) =>
        (Environment.GetEnvironmentVariable("PATH") ?? "").Split(':').Select(d => Path.Combine(d, name)).FirstOrDefault(File.Exists);

    static string Run(string tool, params string[] args)
    {
        var start = new ProcessStartInfo(tool) { RedirectStandardOutput = true, RedirectStandardError = true };
        foreach (var a in args) start.ArgumentList.Add(a);
        using var p = Process.Start(start)!;
        var output = p.StandardOutput.ReadToEndAsync();
        _ = p.StandardError.ReadToEndAsync(); // xdotool warns about the focus on a server without a window manager
        p.WaitForExit();
        return output.Result;
    }
}
