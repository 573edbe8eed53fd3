using OpenTK.Input;

namespace GameFramework;

/// <summary>What the keyboard and mouse looked like at one update.</summary>
public sealed class InputFrame
{
    public HashSet<Key> Keys { get; } = [];
    public HashSet<MouseButton> Buttons { get; } = [];
    public int MouseX { get; set; }
    public int MouseY { get; set; }
}

/// <summary>
/// Buffered input as in book section 1.3.5: a front buffer with this update's state and a back
/// buffer with the previous one, so "pressed" and "released" are edges, not levels.
/// Fed by the window, or by an <see cref="InputScript"/> without any window.
/// </summary>
public sealed class InputManager
{
    static readonly int KeyCount = (int)Key.LastKey + 1;
    static readonly int ButtonCount = (int)MouseButton.LastButton + 1;

    bool[] keyFront = new bool[KeyCount], keyBack = new bool[KeyCount];
    bool[] buttonFront = new bool[ButtonCount], buttonBack = new bool[ButtonCount];
    int mouseX, mouseY, previousMouseX, previousMouseY;
    bool hasMouse;

    /// <summary>Swaps the buffers and takes <paramref name="current"/> as the new front.</summary>
    public void Update(InputFrame current)
    {
        (keyFront, keyBack) = (keyBack, keyFront);
        (buttonFront, buttonBack) = (buttonBack, buttonFront);
        Array.Clear(keyFront);
        Array.Clear(buttonFront);
        foreach (var key in current.Keys) keyFront[(int)key] = true;
        foreach (var button in current.Buttons) buttonFront[(int)button] = true;
        previousMouseX = hasMouse ? mouseX : current.MouseX;
        previousMouseY = hasMouse ? mouseY : current.MouseY;
        mouseX = current.MouseX;
        mouseY = current.MouseY;
        hasMouse = true;
    }

    public bool KeyDown(Key key) => keyFront[(int)key];
    public bool KeyUp(Key key) => !keyFront[(int)key];
    public bool KeyPressed(Key key) => keyFront[(int)key] && !keyBack[(int)key];
    public bool KeyReleased(Key key) => !keyFront[(int)key] && keyBack[(int)key];

    public bool MouseDown(MouseButton button) => buttonFront[(int)button];
    public bool MouseUp(MouseButton button) => !buttonFront[(int)button];
    public bool MousePressed(MouseButton button) => buttonFront[(int)button] && !buttonBack[(int)button];
    public bool MouseReleased(MouseButton button) => !buttonFront[(int)button] && buttonBack[(int)button];

    public int MouseX => mouseX;
    public int MouseY => mouseY;
    public int MouseDeltaX => mouseX - previousMouseX;
    public int MouseDeltaY => mouseY - previousMouseY;
}
