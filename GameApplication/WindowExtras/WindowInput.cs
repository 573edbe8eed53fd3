using GameFramework;
using OpenTK;
using OpenTK.Input;

namespace GameApplication.WindowExtras;

/// <summary>
/// The window's keyboard and mouse as two readers see them: the companion's own keys (<see cref="HostControls"/>)
/// and the game's buffered input (1.3.5), each with the keys pressed since its last look, so a tap released
/// before either looks still counts once.
/// </summary>
internal sealed class WindowInput
{
    readonly HashSet<Key> keysHeld = [];
    readonly HashSet<MouseButton> buttonsHeld = [];
    readonly HashSet<Key> hostTapped = [], gameTapped = [];
    readonly HashSet<MouseButton> buttonsTapped = [];
    readonly Queue<char> typed = new();
    int mouseX, mouseY;

    /// <summary>Listens to the window's key and mouse events.</summary>
    public void Attach(GameWindow window)
    {
        window.KeyDown += (_, e) => { keysHeld.Add(e.Key); hostTapped.Add(e.Key); gameTapped.Add(e.Key); };
        window.KeyUp += (_, e) => keysHeld.Remove(e.Key);
        window.KeyPress += (_, e) => typed.Enqueue(e.KeyChar);
        window.MouseDown += (_, e) => { buttonsHeld.Add(e.Button); buttonsTapped.Add(e.Button); };
        window.MouseUp += (_, e) => buttonsHeld.Remove(e.Button);
        window.MouseMove += (_, e) => (mouseX, mouseY) = (e.X, e.Y);
    }

    /// <summary>A key going down as the keyboard would deliver it to the host (scripted frames).</summary>
    public void PressForHost(Key key)
    {
        keysHeld.Add(key);
        hostTapped.Add(key);
    }

    public void Release(Key key) => keysHeld.Remove(key);

    /// <summary>The characters typed since the last call (the scene browser's filter).</summary>
    public char[] TakeTyped()
    {
        var chars = typed.ToArray();
        typed.Clear();
        return chars;
    }

    /// <summary>What the host sees: every key held or tapped since its last look.</summary>
    public InputFrame ForHost() => Snapshot(hostTapped, forGame: false);

    /// <summary>What the game's next step sees: keys and buttons without the host's own; only the mouse while <paramref name="hostHasKeys"/>.</summary>
    public InputFrame ForGame(bool hostHasKeys)
    {
        var frame = Snapshot(gameTapped, forGame: true);
        return hostHasKeys ? new InputFrame { MouseX = frame.MouseX, MouseY = frame.MouseY } : frame;
    }

    InputFrame Snapshot(HashSet<Key> tapped, bool forGame)
    {
        var frame = new InputFrame { MouseX = mouseX, MouseY = mouseY };
        frame.Keys.UnionWith(keysHeld);
        frame.Keys.UnionWith(tapped);
        tapped.Clear();
        if (forGame)
        {
            frame.Keys.ExceptWith(HostControls.HostOnlyKeys);
            frame.Buttons.UnionWith(buttonsHeld);
            frame.Buttons.UnionWith(buttonsTapped);
            buttonsTapped.Clear();
        }
        return frame;
    }
}
