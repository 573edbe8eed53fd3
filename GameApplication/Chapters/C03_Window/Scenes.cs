using GameFramework;

namespace GameApplication.Chapters.C03_Window;

public static class Scenes
{
    public static IEnumerable<SceneInfo> All =>
    [
        new("clear-window", "1.3.2", "Using callbacks", "Clear the window", () => new ClearWindow(), [0],
            "Render clears the colour and depth buffers to CadetBlue (95,158,160) and swaps; nothing is drawn yet."),
    ];
}
