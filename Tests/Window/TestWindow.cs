using GameApplication;
using GameHosting;
using OpenTK.Input;

namespace Tests.Window;

/// <summary>The learning window opened in this process for a test under Xvfb, and keys tapped into it as the keyboard delivers them.</summary>
internal static class TestWindow
{
    public static void RequireDisplay()
    {
        if (string.IsNullOrEmpty(Environment.GetEnvironmentVariable("DISPLAY")))
            Assert.Ignore("no X display (DISPLAY is not set): the window test runs under Xvfb, as .ci/run does");
    }

    /// <summary>The window on <paramref name="sceneId"/>, shown and its scene started.</summary>
    public static MainGameWindow Open(string sceneId)
    {
        RequireDisplay();
        return Started(MainGameWindow.Open(SceneCatalog.Find(sceneId)));
    }

    /// <summary>
    /// The window on <paramref name="scene"/> driven as the offscreen host drives it (the scene's scripted input, GL
    /// errors thrown), so its frame N can be compared with an offscreen render of frame N.
    /// </summary>
    public static MainGameWindow OpenLikeOffscreen(SceneInfo scene)
    {
        RequireDisplay();
        var window = MainGameWindow.Open(scene);
        window.Script = scene.Script ?? InputScript.None;
        window.ThrowGLErrors = true;
        return Started(window);
    }

    /// <summary>Shows <paramref name="window"/> and starts its scene.</summary>
    public static MainGameWindow Started(MainGameWindow window)
    {
        window.Visible = true;
        window.ProcessEvents();
        window.StartScene();
        return window;
    }

    /// <summary>A press and release of <paramref name="key"/>, then a tick that handles it.</summary>
    public static void Tap(MainGameWindow window, Key key)
    {
        window.Input.Press(key);
        window.Input.Release(key);
        window.Tick(0);
    }
}
