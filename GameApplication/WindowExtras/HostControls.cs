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
        ("F4", "slow motion (x0.25) on/off"),
        ("PageDown/PageUp", "next/previous scene"),
        ("Ctrl+PageDown/PageUp", "next/previous chapter"),
        ("F5", "restart the scene"),
        ("F6", "exercise: student / reference"),
        ("F7", "exercise: side by side, diff, single"),
        ("F12", "save a screenshot"),
        ("Alt+Enter", "fullscreen"),
        ("Escape", "close the browser, or quit"),
    ];

    /// <summary>The keys the window takes for itself, never passed to a scene.</summary>
    public static readonly IReadOnlySet<Key> HostOnlyKeys = new HashSet<Key>
        { Key.F1, Key.F2, Key.Tab, Key.F3, Key.Pause, Key.Period, Key.F4, Key.F5, Key.F6, Key.F7, Key.F12, Key.PageUp, Key.PageDown };

    /// <summary>The key table on one line, printed when the window opens.</summary>
    public static string KeysLine => string.Join(", ", KeyTable.Select(k => $"{k.Keys} {k.Does}"));

    readonly InputManager input = new();

    /// <summary>Reads the host's keys since the last tick and does what they ask.</summary>
    public void Handle()
    {
        input.Update(window.Input.ForHost());
        var chars = window.Input.TakeTyped();
        var navigator = window.Navigator;
        var loop = window.Loop!;
        var comparison = window.Comparison;
        if (navigator.Browsing)
        {
            HandleBrowserKeys(navigator, chars);
            return;
        }
        bool alt = input.KeyDown(Key.AltLeft) || input.KeyDown(Key.AltRight);
        bool ctrl = input.KeyDown(Key.ControlLeft) || input.KeyDown(Key.ControlRight);
        if (alt && input.KeyPressed(Key.Enter)) MainGameWindow.ToggleFullscreen();
        else if (input.KeyPressed(Key.Escape)) window.Exit();
        else if (comparison != null && input.KeyPressed(Key.F6)) comparison.Flip();
        else if (comparison != null && input.KeyPressed(Key.F7)) comparison.NextLayout();
        else if (comparison != null && (input.KeyPressed(Key.PageDown) || input.KeyPressed(Key.PageUp) || input.KeyPressed(Key.F2) || input.KeyPressed(Key.Tab)))
            Console.WriteLine("comparing an exercise: other scenes are not available in this window (F5 restarts both)");
        else if (input.KeyPressed(Key.PageDown)) SwitchTo(ctrl ? navigator.ChapterStart(+1) : navigator.Index + 1);
        else if (input.KeyPressed(Key.PageUp)) SwitchTo(ctrl ? navigator.ChapterStart(-1) : navigator.Index - 1);
        else if (input.KeyPressed(Key.F5)) SwitchTo(navigator.Index);
        else if (input.KeyPressed(Key.F1)) window.Overlay.ShowingHelp = !window.Overlay.ShowingHelp;
        else if (input.KeyPressed(Key.F2) || input.KeyPressed(Key.Tab)) navigator.OpenBrowser();
        else if (input.KeyPressed(Key.F3) || input.KeyPressed(Key.Pause)) loop.Paused = !loop.Paused;
        else if (input.KeyPressed(Key.F4)) loop.SlowMotion = !loop.SlowMotion;
        else if (input.KeyPressed(Key.Period) || (loop.Paused && input.KeyPressed(Key.Right)))
        {
            // `.`: pauses if running, then advances exactly one fixed step.
            loop.Paused = true;
            loop.RequestStep();
        }
        else if (input.KeyPressed(Key.F12)) window.Screenshot.Request(navigator.Scene.Id);
    }

    void HandleBrowserKeys(SceneNavigator navigator, char[] chars)
    {
        var browser = navigator.Browser;
        if (input.KeyPressed(Key.Escape) || input.KeyPressed(Key.F2) || input.KeyPressed(Key.Tab)) { navigator.CloseBrowser(); return; }
        if (input.KeyPressed(Key.Enter) || input.KeyPressed(Key.KeypadEnter))
        {
            navigator.CloseBrowser();
            if (browser.Highlighted is int chosen) SwitchTo(chosen);
            return;
        }
        if (input.KeyPressed(Key.Up)) browser.Move(-1);
        if (input.KeyPressed(Key.Down)) browser.Move(+1);
        if (input.KeyPressed(Key.PageUp)) browser.Move(-10);
        if (input.KeyPressed(Key.PageDown)) browser.Move(+10);
        if (input.KeyPressed(Key.BackSpace)) browser.Backspace();
        foreach (char c in chars) browser.Type(c);
    }

    void SwitchTo(int index)
    {
        window.StopScene();
        window.Navigator.MoveTo(index);
        window.StartScene();
    }
}
