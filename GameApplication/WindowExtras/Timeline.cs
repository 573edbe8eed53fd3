using GameFramework;
using GameHosting;

namespace GameApplication.WindowExtras;

/// <summary>
/// The scene's timeline in the window: jump to frame N (F8 and a typed number, Enter), to the next golden frame
/// (F9), or one frame back (`,`). Scenes are deterministic, so going anywhere is a replay from frame 0: a new
/// game, Initialize and Resize, then the steps up to N, each with the input its step had in this run (the
/// keyboard's, recorded as it was fed) and the scene's script after that, which is the offscreen host's input,
/// so the window's frame N after a jump or a step back is the offscreen frame N.
/// </summary>
internal sealed class Timeline(MainGameWindow window)
{
    readonly List<InputFrame> inputs = []; // the input of each step since the scene started

    /// <summary>The frame number being typed after F8, or null.</summary>
    public string? Typed { get; private set; }

    public bool Typing => Typed != null;

    /// <summary>Follows a new run of the scene: records what each of its steps sees.</summary>
    public void Follow(FixedStepLoop loop)
    {
        inputs.Clear();
        loop.Stepped += inputs.Add;
    }

    /// <summary>Restarts the scene and replays it, paused, up to <paramref name="frame"/>.</summary>
    public void JumpTo(int frame)
    {
        frame = Math.Clamp(frame, 0, Cli.OptionValues.MaxFrame);
        var seen = inputs.ToArray();
        window.StopScene();
        window.StartScene();
        var loop = window.Loop!;
        loop.Paused = true;
        var script = window.Script ?? window.Navigator.Scene.Script ?? InputScript.None;
        while (loop.Frame < frame)
        {
            int next = loop.Frame + 1;
            loop.Step(next <= seen.Length ? seen[next - 1] : script.FrameAt(next));
        }
    }

    public void StepBack() => JumpTo(Math.Max(0, window.Loop!.Frame - 1));

    /// <summary>The first golden frame after the current one, or the first again after the last.</summary>
    public void NextGolden()
    {
        var goldens = window.Navigator.Scene.GoldenFrames;
        if (goldens.Length == 0) return;
        int now = window.Loop!.Frame;
        JumpTo(goldens.Where(g => g > now).DefaultIfEmpty(goldens.Min()).Min());
    }

    public void StartTyping() => Typed = "";

    /// <summary>A key or character while a frame number is typed: digits, BackSpace, Enter jumps, Escape cancels.</summary>
    public void Handle(KeyEvent e)
    {
        if (e.IsChar)
        {
            if (char.IsAsciiDigit(e.Char) && Typed!.Length < 6) Typed += e.Char;
            return;
        }
        switch (e.Key)
        {
            case OpenTK.Input.Key.BackSpace when Typed!.Length > 0: Typed = Typed[..^1]; break;
            case OpenTK.Input.Key.Escape: Typed = null; break;
            case OpenTK.Input.Key.Enter or OpenTK.Input.Key.KeypadEnter:
                string typed = Typed!;
                Typed = null;
                if (typed.Length > 0) JumpTo(int.Parse(typed, System.Globalization.CultureInfo.InvariantCulture));
                break;
        }
    }
}
