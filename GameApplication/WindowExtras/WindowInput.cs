using GameFramework;
using OpenTK;
using OpenTK.Input;

namespace GameApplication.WindowExtras;

/// <summary>One key press or typed character, in the order the keyboard sent them, with the modifiers held at the time;
/// or a turn of the mouse wheel or a left click, which the host takes only in the browser.</summary>
internal readonly record struct KeyEvent(Key Key, char Char, bool Alt, bool Ctrl)
{
    public static KeyEvent Press(Key key, bool alt = false, bool ctrl = false) => new(key, '\0', alt, ctrl);
    public static KeyEvent Typed(char c) => new(Key.Unknown, c, false, false);
    public static KeyEvent Wheeled(int notches) => new(Key.Unknown, '\0', false, false) { Wheel = notches };
    public static KeyEvent Clicked(int x, int y) => new(Key.Unknown, '\0', false, false) { Click = (x, y) };
    public bool IsChar => Char != '\0';

    /// <summary>Notches the wheel turned, away from the user positive; 0 for a key.</summary>
    public int Wheel { get; init; }

    /// <summary>Where the left button went down, in pixels from the window's top-left; null for a key.</summary>
    public (int X, int Y)? Click { get; init; }
}

/// <summary>
/// The window's keyboard and mouse as two readers see them. The companion's own keys (<see cref="HostControls"/>)
/// arrive as a queue of events, each press handled once however many come between two frames (four Downs move
/// the browser four rows, Escape Escape closes it and quits). The game's buffered input (1.3.5) is a state per
/// step, so its presses are queued too and spread over the steps: a key pressed twice before a step is down in
/// one step, up in the next and down again in the one after, and each press is an edge the scene sees.
/// </summary>
internal sealed class WindowInput
{
    readonly HashSet<Key> keysHeld = [];
    readonly HashSet<MouseButton> buttonsHeld = [];
    readonly Queue<KeyEvent> hostEvents = new();
    readonly Queue<Key> gamePresses = new();
    readonly HashSet<Key> lastGameKeys = []; // the keys down in the game's last step
    readonly HashSet<MouseButton> buttonsTapped = [];
    int mouseX, mouseY;
    bool alt, ctrl;

    /// <summary>Listens to the window's key and mouse events.</summary>
    public void Attach(GameWindow window)
    {
        window.KeyDown += (_, e) =>
        {
            if (e.IsRepeat) return; // auto-repeat is not a press
            Press(e.Key, e.Alt, e.Control);
        };
        window.KeyUp += (_, e) => Release(e.Key);
        window.KeyPress += (_, e) => hostEvents.Enqueue(KeyEvent.Typed(e.KeyChar));
        window.MouseDown += (_, e) =>
        {
            buttonsHeld.Add(e.Button);
            buttonsTapped.Add(e.Button);
            if (e.Button == MouseButton.Left) Click(e.X, e.Y);
        };
        window.MouseWheel += (_, e) => Wheel(e.Delta);
        window.MouseUp += (_, e) => buttonsHeld.Remove(e.Button);
        window.MouseMove += (_, e) => (mouseX, mouseY) = (e.X, e.Y);
    }

    /// <summary>A key going down, as the window's KeyDown event delivers it (and scripted frames and tests).</summary>
    public void Press(Key key, bool alt = false, bool ctrl = false)
    {
        keysHeld.Add(key);
        if (key is Key.AltLeft or Key.AltRight) this.alt = true;
        if (key is Key.ControlLeft or Key.ControlRight) this.ctrl = true;
        hostEvents.Enqueue(KeyEvent.Press(key, alt || this.alt, ctrl || this.ctrl));
        // The host's own keys never reach the game; a paused game keeps at most a burst's worth.
        if (!HostControls.HostOnlyKeys.Contains(key) && gamePresses.Count < MaxQueuedPresses) gamePresses.Enqueue(key);
    }

    const int MaxQueuedPresses = 64;

    /// <summary>A left click at (x, y), as the window's MouseDown event delivers it (and tests).</summary>
    public void Click(int x, int y) => hostEvents.Enqueue(KeyEvent.Clicked(x, y));

    /// <summary>The wheel turned <paramref name="notches"/>, as the window's MouseWheel event delivers it (and tests).</summary>
    public void Wheel(int notches)
    {
        if (notches != 0) hostEvents.Enqueue(KeyEvent.Wheeled(notches));
    }

    /// <summary>The host took the left button's click (the browser): the game sees neither the tap nor the button held.</summary>
    public void TakeClick()
    {
        buttonsTapped.Remove(MouseButton.Left);
        buttonsHeld.Remove(MouseButton.Left);
    }

    /// <summary>A character typed, as the window's KeyPress event delivers it.</summary>
    public void Type(char c) => hostEvents.Enqueue(KeyEvent.Typed(c));

    public void Release(Key key)
    {
        keysHeld.Remove(key);
        if (key is Key.AltLeft or Key.AltRight) alt = false;
        if (key is Key.ControlLeft or Key.ControlRight) ctrl = false;
    }

    /// <summary>The host's key presses and typed characters since its last look, in order; the game's presses are kept.</summary>
    public KeyEvent[] TakeHostEvents()
    {
        var events = hostEvents.ToArray();
        hostEvents.Clear();
        return events;
    }

    /// <summary>The keys held now (the host's modifiers, Right while paused).</summary>
    public bool IsHeld(Key key) => keysHeld.Contains(key);

    /// <summary>What the game's next step sees: keys and buttons without the host's own; only the mouse while <paramref name="hostHasKeys"/>.</summary>
    public InputFrame ForGame(bool hostHasKeys)
    {
        var frame = new InputFrame { MouseX = mouseX, MouseY = mouseY };
        if (hostHasKeys)
        {
            gamePresses.Clear(); // the browser had them
            lastGameKeys.Clear();
            buttonsTapped.Clear();
            return frame;
        }
        frame.Keys.UnionWith(keysHeld);
        // This step's presses: the queue up to the first key pressed twice, or down in the last step, which
        // is up in this one so that its press is an edge in the next.
        var pressed = new HashSet<Key>();
        while (gamePresses.TryPeek(out var next) && !pressed.Contains(next) && !lastGameKeys.Contains(next))
            pressed.Add(gamePresses.Dequeue());
        foreach (var key in gamePresses) if (lastGameKeys.Contains(key) && !pressed.Contains(key)) frame.Keys.Remove(key);
        frame.Keys.UnionWith(pressed);
        lastGameKeys.Clear();
        lastGameKeys.UnionWith(frame.Keys);
        frame.Keys.ExceptWith(HostControls.HostOnlyKeys);
        frame.Buttons.UnionWith(buttonsHeld);
        frame.Buttons.UnionWith(buttonsTapped);
        buttonsTapped.Clear();
        return frame;
    }
}
