using GameFramework;
using OpenTK.Input;

namespace GameApplication.WindowExtras;

/// <summary>
/// The companion's keys in the window: stepping through the catalogue, the browser and help, pause, single step and
/// slow motion, restart, the exercise comparison's views, screenshots; read before every tick of the game's loop.
/// </summary>
public sealed class HostControls(MainGameWindow window)
{
    /// <summary>
    /// The window's own keys. None is a key a catalogue scene reads (Space, letters, arrows belong to scenes;
    /// a test checks every scene's Keys), except Right, which steps only while paused, when no scene sees input.
    /// </summary>
    public static readonly IReadOnlyList<(string Keys, string Does)> KeyTable =
    [
        ("F1", "help overlay on/off"),
        ("F2 or Tab", "scene browser (type to filter)"),
        ("F3 or Pause", "pause/resume the scene's Update"),
        (". or Right", "paused: one 1/60 s step"),
        (",", "one frame back (replayed from 0)"),
        ("F8", "go to frame: type its number, Enter"),
        ("F9", "next golden frame"),
        ("click the top bar", "paused: go to that frame"),
        ("F4", "slow motion (x0.25) on/off"),
        ("PageDown/PageUp", "next/previous scene"),
        ("Ctrl+PageDown/PageUp", "next/previous chapter"),
        ("F5", "restart the scene"),
        ("F6", "exercise: student / reference"),
        ("F7", "exercise: side by side, diff, single"),
        ("F10", "open the source in $VISUAL/$EDITOR"),
        ("F12", "save a screenshot"),
        ("Alt+Enter", "fullscreen"),
        ("Escape", "close the browser, or quit"),
    ];

    /// <summary>The keys the window takes for itself, never passed to a scene.</summary>
    public static readonly IReadOnlySet<Key> HostOnlyKeys = new HashSet<Key>
        { Key.F1, Key.F2, Key.Tab, Key.F3, Key.Pause, Key.Period, Key.F4, Key.F5, Key.F6, Key.F7, Key.F8, Key.F9, Key.Comma, Key.F10, Key.F12, Key.PageUp, Key.PageDown };

    /// <summary>The key table on one line, printed when the window opens.</summary>
    public static string KeysLine => string.Join(", ", KeyTable.Select(k => $"{k.Keys} {k.Does}"));

    /// <summary>Handles the host's key presses and typed characters since the last tick, each once and in order.</summary>
    public void Handle()
    {
        foreach (var e in window.Input.TakeHostEvents())
        {
            if (window.IsExiting) return;
            if (window.Navigator.Browsing) HandleBrowserKey(window.Navigator, e);
            else if (window.Timeline.Typing) window.Timeline.Handle(e);
            else if (e.Click is (int x, int y)) ClickScrubBar(x, y);
            else if (!e.IsChar) HandleKey(e);
        }
    }

    /// <summary>A left click on the scrub bar goes to the frame under it; anywhere else it is the scene's.</summary>
    void ClickScrubBar(int x, int y)
    {
        if (window.Overlay.ScrubBarFrameAt(window, x, y) is not int frame) return;
        window.Input.TakeClick();
        window.Timeline.JumpTo(frame);
    }

    void HandleKey(KeyEvent e)
    {
        var navigator = window.Navigator;
        var loop = window.Loop!;
        var comparison = window.Comparison;
        var key = e.Key;
        if (e.Alt && key is Key.Enter or Key.KeypadEnter) MainGameWindow.ToggleFullscreen();
        else if (key == Key.Escape) window.Exit();
        else if (comparison != null && key == Key.F6) comparison.Flip();
        else if (comparison != null && key == Key.F7) comparison.NextLayout();
        else if (comparison != null && key is Key.PageDown or Key.PageUp or Key.F2 or Key.Tab)
            Console.WriteLine("comparing an exercise: other scenes are not available in this window (F5 restarts both)");
        else if (key == Key.PageDown) SwitchTo(e.Ctrl ? navigator.ChapterStart(+1) : navigator.Index + 1);
        else if (key == Key.PageUp) SwitchTo(e.Ctrl ? navigator.ChapterStart(-1) : navigator.Index - 1);
        else if (key == Key.F5) SwitchTo(navigator.Index);
        else if (key == Key.F1) window.Overlay.ShowingHelp = !window.Overlay.ShowingHelp;
        else if (key is Key.F2 or Key.Tab) navigator.OpenBrowser();
        else if (key is Key.F3 or Key.Pause) loop.Paused = !loop.Paused;
        else if (key == Key.F4) loop.SlowMotion = !loop.SlowMotion;
        else if (key == Key.Period || (loop.Paused && key == Key.Right))
        {
            // `.`: pauses if running, then advances exactly one fixed step (each press one more).
            loop.Paused = true;
            loop.RequestStep();
        }
        else if (key == Key.Comma) window.Timeline.StepBack();
        else if (key == Key.F8) window.Timeline.StartTyping();
        else if (key == Key.F9) window.Timeline.NextGolden();
        else if (key == Key.F10) window.Editor.Open(navigator.Source, window.Notice);
        else if (key == Key.F12) window.Screenshot.Request(navigator.Scene.Id);
    }

    void HandleBrowserKey(SceneNavigator navigator, KeyEvent e)
    {
        var browser = navigator.Browser;
        if (e.IsChar) { browser.Type(e.Char); return; }
        if (e.Wheel != 0) { browser.Move(-WheelRows * e.Wheel); return; }
        if (e.Click is (int x, int y))
        {
            window.Input.TakeClick();
            if (window.Overlay.ChoiceAt(x, y) is int clicked) Open(clicked);
            return;
        }
        switch (e.Key)
        {
            case Key.Escape or Key.F2 or Key.Tab: navigator.CloseBrowser(); break;
            case Key.Enter or Key.KeypadEnter: Open(browser.Highlighted); break;
            case Key.F8: if (Open(browser.Highlighted)) window.Timeline.StartTyping(); break;
            case Key.F9: if (Open(browser.Highlighted)) window.Timeline.NextGolden(); break;
            case Key.Up: browser.Move(-1); break;
            case Key.Down: browser.Move(+1); break;
            case Key.PageUp: browser.Move(-10); break;
            case Key.PageDown: browser.Move(+10); break;
            case Key.BackSpace: browser.Backspace(); break;
        }
    }

    /// <summary>Rows the browser moves per notch of the mouse wheel.</summary>
    public const int WheelRows = 3;

    /// <summary>Closes the browser and switches to <paramref name="chosen"/>, if any; whether it did.</summary>
    bool Open(int? chosen)
    {
        window.Navigator.CloseBrowser();
        if (chosen is not int index) return false;
        SwitchTo(index);
        return true;
    }

    void SwitchTo(int index)
    {
        window.StopScene();
        window.Navigator.MoveTo(index);
        window.StartScene();
    }
}
