using System.Drawing;
using GameFramework;
using GameFramework.Hosting;
using GameFramework.Imaging;
using OpenTK;
using OpenTK.Graphics;
using OpenTK.Input;

namespace GameApplication;

/// <summary>
/// The window of book section 1.3: 800x600, CadetBlue clear, callbacks forwarded to the current
/// <see cref="Game"/>, Alt+Enter fullscreen. The companion adds stepping through the scene catalogue.
/// </summary>
public sealed class MainGameWindow : GameWindow
{
    public const int DefaultWidth = 800, DefaultHeight = 600;

    /// <summary>Global reference, as in the book.</summary>
    public static MainGameWindow? Window;
    public static bool IsFullscreen;

    public const string HostKeys =
        "PageDown/PageUp next/previous scene, Ctrl+PageDown/PageUp next/previous chapter, F5 restart, " +
        "F12 save screenshot, F1 help, Alt+Enter fullscreen, Escape quit";

    readonly HashSet<Key> keysHeld = [];
    readonly HashSet<MouseButton> buttonsHeld = [];
    // Pressed since the last update, so a tap released before the update still counts once.
    readonly HashSet<Key> keysTapped = [];
    readonly HashSet<MouseButton> buttonsTapped = [];
    int mouseX, mouseY;
    int sceneIndex;
    SceneDriver? driver;
    bool reportedError;

    MainGameWindow(int sceneIndex)
        // The offscreen context's buffers: 24-bit depth, 8-bit stencil (1.11's shadows and mirror), no
        // multisampling, a 16-bit accumulation buffer (1.11's motion blur), so both hosts show the same frame.
        : base(DefaultWidth, DefaultHeight, new GraphicsMode(new ColorFormat(8, 8, 8, 8), 24, 8, 0, new ColorFormat(16, 16, 16, 16)), "Game Name")
    {
        this.sceneIndex = sceneIndex;
        VSync = VSyncMode.On; // on by default, but take no chances
        Load += (_, _) => StartScene();
        UpdateFrame += (_, e) => UpdateScene((float)e.Time);
        RenderFrame += (_, _) => { RenderScene(); SwapBuffers(); };
        Unload += (_, _) => StopScene();
        KeyDown += (_, e) => { keysHeld.Add(e.Key); keysTapped.Add(e.Key); };
        KeyUp += (_, e) => keysHeld.Remove(e.Key);
        MouseDown += (_, e) => { buttonsHeld.Add(e.Button); buttonsTapped.Add(e.Button); };
        MouseUp += (_, e) => buttonsHeld.Remove(e.Button);
        MouseMove += (_, e) => (mouseX, mouseY) = (e.X, e.Y);
    }

    // A scene that is not in the catalogue (the OBJ viewer of `view FILE`), shown until PageUp/PageDown.
    SceneInfo? outsideScene;

    SceneInfo Scene => outsideScene ?? SceneCatalog.All[sceneIndex];

    bool showingKeys;

    /// <summary>"1.4.9 Quadrilaterals and Polygons — Sample (2/15)", as the window title.</summary>
    string SceneTitle => $"{Scene.Section} {Scene.SectionTitle} — {Scene.Title}" +
        (outsideScene == null ? $" ({sceneIndex + 1}/{SceneCatalog.All.Count})" : "") + "   [F1: keys]";

    /// <summary>F1 shows the keys in the title (and on the console) until pressed again.</summary>
    void ToggleKeyHelp()
    {
        showingKeys = !showingKeys;
        string keys = Scene.Keys.Length > 0 ? $"Scene: {Scene.Keys}. {HostKeys}" : HostKeys;
        Title = showingKeys ? keys : SceneTitle;
        if (showingKeys) Console.WriteLine($"Keys: {keys}");
    }

    /// <summary>Opens the window; fails with an <see cref="EnvironmentError"/> when there is no X display.</summary>
    public static MainGameWindow Open(SceneInfo scene)
    {
        if (string.IsNullOrEmpty(Environment.GetEnvironmentVariable("DISPLAY")))
            throw new EnvironmentError("no X display: DISPLAY is not set (on a headless machine use `xvfb-run -a`, from `sudo apt-get install xvfb xauth`; or render offscreen with `render`)");
        GameFramework.Native.OpenTKNative.Install();
        try
        {
            int index = SceneCatalog.IndexOf(scene);
            Window = new MainGameWindow(Math.Max(index, 0)) { outsideScene = index < 0 ? scene : null };
            return Window;
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            throw new EnvironmentError($"cannot open a GL window on DISPLAY={Environment.GetEnvironmentVariable("DISPLAY")}: {e.Message}");
        }
    }

    public static void ToggleFullscreen()
    {
        if (Window == null) return;
        if (IsFullscreen)
        {
            Window.WindowBorder = WindowBorder.Resizable;
            Window.WindowState = WindowState.Normal;
            Window.ClientSize = new Size(DefaultWidth, DefaultHeight); // or it shrinks a pixel a frame
        }
        else
        {
            Window.WindowBorder = WindowBorder.Hidden;
            Window.WindowState = WindowState.Fullscreen;
        }
        IsFullscreen = !IsFullscreen;
    }

    protected override void OnResize(EventArgs e)
    {
        base.OnResize(e); // You must call this!
        Rectangle drawingArea = ClientRectangle;
        driver?.Resize(drawingArea.Width, drawingArea.Height);
    }

    void StartScene()
    {
        driver = new SceneDriver(Scene.Create());
        driver.Start(ClientSize.Width, ClientSize.Height);
        reportedError = false;
        showingKeys = false;
        Title = SceneTitle;
        Console.WriteLine($"{Scene.Section} {Scene.Title}: {Scene.Teaches}" + (Scene.Keys.Length > 0 ? $" Keys: {Scene.Keys}" : ""));
    }

    void StopScene()
    {
        driver?.Stop();
        driver = null;
    }

    void SwitchTo(int index)
    {
        StopScene();
        if (index != sceneIndex) outsideScene = null;
        sceneIndex = (index % SceneCatalog.All.Count + SceneCatalog.All.Count) % SceneCatalog.All.Count;
        StartScene();
    }

    InputFrame CurrentInput()
    {
        var frame = new InputFrame { MouseX = mouseX, MouseY = mouseY };
        frame.Keys.UnionWith(keysHeld);
        frame.Keys.UnionWith(keysTapped);
        frame.Buttons.UnionWith(buttonsHeld);
        frame.Buttons.UnionWith(buttonsTapped);
        keysTapped.Clear();
        buttonsTapped.Clear();
        return frame;
    }

    void UpdateScene(float dTime)
    {
        if (driver == null) return;
        driver.Update(dTime, CurrentInput());
        var input = driver.Input;
        bool alt = input.KeyDown(Key.AltLeft) || input.KeyDown(Key.AltRight);
        bool ctrl = input.KeyDown(Key.ControlLeft) || input.KeyDown(Key.ControlRight);
        if (alt && input.KeyPressed(Key.Enter)) ToggleFullscreen();
        else if (input.KeyPressed(Key.Escape)) Exit();
        else if (input.KeyPressed(Key.PageDown)) SwitchTo(ctrl ? ChapterStart(+1) : sceneIndex + 1);
        else if (input.KeyPressed(Key.PageUp)) SwitchTo(ctrl ? ChapterStart(-1) : sceneIndex - 1);
        else if (input.KeyPressed(Key.F5)) SwitchTo(sceneIndex);
        else if (input.KeyPressed(Key.F1)) ToggleKeyHelp();
        else if (input.KeyPressed(Key.F12)) SaveScreenshotNextFrame = $"screenshot-{Scene.Id}-{DateTime.Now:yyyyMMdd-HHmmss}.png";
    }

    /// <summary>The first scene of the next (+1) or previous (-1) chapter.</summary>
    int ChapterStart(int direction)
    {
        var all = SceneCatalog.All;
        string chapter = Scene.Chapter;
        int i = sceneIndex;
        do i = (i + direction + all.Count) % all.Count; while (all[i].Chapter == chapter && i != sceneIndex);
        while (i > 0 && all[i - 1].Chapter == all[i].Chapter) i--;
        return i;
    }

    string? SaveScreenshotNextFrame;

    void RenderScene()
    {
        if (driver == null) return;
        driver.Render();
        try { GLCheck.ThrowIfError($"{Scene.Id} frame"); }
        catch (GLErrorException e) when (!reportedError)
        {
            Console.Error.WriteLine(e.Message);
            reportedError = true;
        }
        catch (GLErrorException) { }
        if (SaveScreenshotNextFrame != null)
        {
            Png.Write(SaveScreenshotNextFrame, FrameCapture.Read(ClientSize.Width, ClientSize.Height));
            Console.WriteLine($"saved {SaveScreenshotNextFrame}");
            SaveScreenshotNextFrame = null;
        }
    }

    /// <summary>
    /// Runs the scene for <paramref name="frames"/> fixed 1/60 s steps instead of real time, each an
    /// update and a render, and returns the last frame: equal to the offscreen frame of that number.
    /// </summary>
    public RgbaImage RunFrames(int frames, InputScript? script)
    {
        script ??= Scene.Script ?? InputScript.None;
        Visible = true;
        ProcessEvents();
        var scripted = new SceneDriver(Scene.Create());
        scripted.Start(ClientSize.Width, ClientSize.Height);
        GLCheck.ThrowIfError("Initialize and Resize");
        RgbaImage? last = null;
        // Frame 0 is the render before any update, as in the offscreen host.
        for (int i = 0; i <= frames; i++)
        {
            ProcessEvents();
            if (i > 0) scripted.Update(SceneDriver.FixedTimestep, script.FrameAt(i));
            scripted.Render();
            GLCheck.ThrowIfError($"rendering frame {i}");
            if (i == frames) last = FrameCapture.Read(ClientSize.Width, ClientSize.Height);
            SwapBuffers();
        }
        scripted.Stop();
        return last!;
    }
}
