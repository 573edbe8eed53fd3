using GameFramework;
using OpenTK.Input;

namespace GameHosting;

/// <summary>
/// Scripted input for tests and the CLI: keys and buttons held over ranges of updates, and the
/// mouse moving in straight lines. Update numbers start at 1 (the first <c>Update</c> call).
/// </summary>
public sealed class InputScript
{
    readonly List<(int From, int To, Key Key)> keys = [];
    readonly List<(int From, int To, MouseButton Button)> buttons = [];
    readonly List<(int From, int To, int X0, int Y0, int X1, int Y1)> moves = [];

    public static readonly InputScript None = new();

    /// <summary>Holds <paramref name="key"/> down for updates <paramref name="from"/>..<paramref name="to"/> inclusive.</summary>
    public InputScript Hold(Key key, int from, int to) { keys.Add((from, to, key)); return this; }

    public InputScript HoldButton(MouseButton button, int from, int to) { buttons.Add((from, to, button)); return this; }

    /// <summary>Moves the mouse linearly from (x0,y0) at update <paramref name="from"/> to (x1,y1) at <paramref name="to"/>.</summary>
    public InputScript MoveMouse(int from, int to, int x0, int y0, int x1, int y1) { moves.Add((from, to, x0, y0, x1, y1)); return this; }

    /// <summary>A left-button drag: the button is held while the mouse moves.</summary>
    public InputScript Drag(int from, int to, int x0, int y0, int x1, int y1) =>
        HoldButton(MouseButton.Left, from, to).MoveMouse(from, to, x0, y0, x1, y1);

    public InputFrame FrameAt(int update)
    {
        var frame = new InputFrame();
        foreach (var (from, to, key) in keys)
            if (update >= from && update <= to) frame.Keys.Add(key);
        foreach (var (from, to, button) in buttons)
            if (update >= from && update <= to) frame.Buttons.Add(button);
        // The mouse stays where the last move that has started put it.
        foreach (var (from, to, x0, y0, x1, y1) in moves)
        {
            if (update < from) continue;
            float t = to == from ? 1 : Math.Clamp((update - from) / (float)(to - from), 0, 1);
            frame.MouseX = (int)MathF.Round(x0 + (x1 - x0) * t);
            frame.MouseY = (int)MathF.Round(y0 + (y1 - y0) * t);
        }
        return frame;
    }
}
