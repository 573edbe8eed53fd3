namespace GameApplication.WindowExtras;

/// <summary>A line the window shows at the bottom for three seconds after something it did (F12 saved a screenshot, F10 opened the source or cannot).</summary>
internal sealed class OnScreenNotice
{
    /// <summary>How many rendered frames a notice stays on screen (three seconds at 60 Hz).</summary>
    public const int Frames = 180;

    int framesLeft;

    /// <summary>The notice on screen now, or null.</summary>
    public string? Text { get; private set; }

    public void Show(string text)
    {
        Text = text;
        framesLeft = Frames;
    }

    /// <summary>One rendered frame of the notice gone.</summary>
    public void CountFrame()
    {
        if (framesLeft > 0 && --framesLeft == 0) Text = null;
    }
}
