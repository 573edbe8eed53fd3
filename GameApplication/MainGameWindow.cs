using System.Drawing;
using GameApplication.Overlay;
using GameApplication.WindowExtras;
using GameFramework;
using GameHosting;
using OpenTK;
using OpenTK.Graphics;

namespace GameApplication;

/// <summary>
/// The window of book section 1.3: 800x600, the callbacks Initialize (Load), Update (UpdateFrame), Render
/// (RenderFrame) and Shutdown (Unload) forwarded to the <see cref="Game"/> it drives (1.3.4's static reference,
/// <see cref="TheGame"/>), OnResize, and Alt+Enter fullscreen (1.3.3). The game is stepped by the fixed-step loop
/// the offscreen host uses too, so the window's frame N is the offscreen frame N. What the companion adds to the
/// book's window lives in classes of their own in <c>WindowExtras/</c>: <see cref="SceneNavigator"/> (which scene),
/// <see cref="HostControls"/> and <see cref="WindowInput"/> (the companion's keys), <see cref="WindowOverlay"/>
/// (help, browser, status line, scrub bar), <see cref="Timeline"/> (jump, step back), <see cref="HotReload"/> (an edit
/// applied by <c>dotnet watch</c> replays the scene), <see cref="Comparison"/> (an exercise against its reference),
/// <see cref="StencilTarget"/>, <see cref="Screenshot"/> and <see cref="ScriptedFrames"/> (frames for tests).
/// </summary>
public sealed class MainGameWindow : GameWindow
{
    public const int DefaultWidth = 800, DefaultHeight = 600;

    /// <summary>Global reference to the window, as in the book.</summary>
    public static MainGameWindow? Window { get; private set; }
    public static bool IsFullscreen { get; private set; }

    /// <summary>The game the window drives (the book's <c>TheGame</c>), stepped by <see cref="Loop"/>.</summary>
    public Game? TheGame => Loop?.Driver.Game;

    // The offscreen context's buffers: 24-bit depth, 8-bit stencil (1.11's shadows and mirror), no
    // multisampling, a 16-bit accumulation buffer (1.11's motion blur), so both hosts show the same frame.
    internal static readonly GraphicsMode Mode = new(new ColorFormat(8, 8, 8, 8), 24, 8, 0, new ColorFormat(16, 16, 16, 16));

    internal FixedStepLoop? Loop { get; private set; }
    internal SceneNavigator Navigator { get; }
    internal WindowInput Input { get; } = new();
    internal WindowOverlay Overlay { get; } = new();
    internal Comparison? Comparison { get; private init; }
    internal OnScreenNotice Notice { get; } = new(); // F12's and F10's line at the bottom
    internal Screenshot Screenshot { get; }
    internal SourceEditor Editor { get; set; } = new();
    internal Timeline Timeline { get; }
    internal HotReload HotReload { get; }
    internal InputScript? Script { get; set; } // scripted input instead of the keyboard (ScriptedFrames)
    internal bool ThrowGLErrors { get; set; }
    readonly HostControls controls;
    readonly StencilTarget stencil = new();
    bool reportedError;

    MainGameWindow(SceneInfo scene, Comparison? comparison)
        : base(DefaultWidth, DefaultHeight, Mode, "Game Name")
    {
        Navigator = new SceneNavigator(scene);
        Comparison = comparison;
        Screenshot = new Screenshot(Notice);
        controls = new HostControls(this);
        Timeline = new Timeline(this);
        HotReload = new HotReload(this);
        VSync = VSyncMode.On; // on by default, but take no chances
        Load += Initialize;
        UpdateFrame += Update;
        RenderFrame += Render;
        Unload += Shutdown;
        Input.Attach(this);
    }

    /// <summary>Opens the window; fails with an <see cref="EnvironmentError"/> when there is no display (Linux: no X display).</summary>
    public static MainGameWindow Open(SceneInfo scene, Comparison? comparison = null)
    {
        // Linux windows are X11 windows; Windows always has its desktop.
        bool x11 = OperatingSystem.IsLinux();
        if (x11 && string.IsNullOrEmpty(Environment.GetEnvironmentVariable("DISPLAY")))
            throw new EnvironmentError("no X display: DISPLAY is not set (on a headless machine use `xvfb-run -a`, from `sudo apt-get install xvfb xauth`; or render offscreen with `render`)");
        GameHosting.Native.OpenTKNative.Install();
        // OpenTK 2.0 takes its SDL2 backend when libSDL2 is installed, and SDL2's window ignores the mode's
        // accumulation buffer (motion blur's GL.Accum was an InvalidOperation); the native X11/GLX one asks for it.
        OpenTK.Toolkit.Init(new OpenTK.ToolkitOptions { Backend = OpenTK.PlatformBackend.PreferNative });
        try
        {
            Window = new MainGameWindow(scene, comparison);
            return Window;
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            throw new EnvironmentError($"cannot open a GL window{(x11 ? $" on DISPLAY={Environment.GetEnvironmentVariable("DISPLAY")}" : "")}: {e.Message}");
        }
    }

    /// <summary>Opens the window on an exercise with the student's scene and the reference in step (F6 flips, F7 side by side / diff).</summary>
    public static MainGameWindow OpenComparison(SceneInfo exercise, GradingWorker.ExerciseImplementation student)
    {
        if (student.Create == null) throw new UserError(student.Problem ?? $"no scene for {exercise.Id}");
        return Open(exercise, new Comparison(exercise, student));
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
        Loop?.Driver.Resize(drawingArea.Width, drawingArea.Height);
        Comparison?.Resize(this, drawingArea.Width, drawingArea.Height);
    }

    void Initialize(object? sender, EventArgs e)
    {
        StartScene();
        HotReload.ResumeIfRestarted();
    }

    void Update(object? sender, FrameEventArgs e) => Tick(e.Time);

    void Render(object? sender, FrameEventArgs e)
    {
        Overlay.CountFrame(e.Time);
        Notice.CountFrame();
        if (Loop != null)
        {
            RenderGame();
            DrawOverlay();
        }
        SwapBuffers();
    }

    void Shutdown(object? sender, EventArgs e)
    {
        StopScene();
        stencil.Delete();
        Overlay.Dispose();
        Comparison?.Dispose();
    }

    /// <summary>Creates the current scene's game and starts it (Initialize, Resize) on a new fixed-step loop.</summary>
    internal void StartScene()
    {
        bool paused = Loop?.Paused ?? false, slow = Loop?.SlowMotion ?? false; // kept across scene switches
        Comparison?.Activate(this, reference: false);
        stencil.ReadWindowStencil();
        var driver = new SceneDriver(Comparison?.Student.Create!() ?? Navigator.Scene.Create());
        driver.Start(ClientSize.Width, ClientSize.Height);
        Loop = new FixedStepLoop(driver) { Paused = paused, SlowMotion = slow };
        Comparison?.StartReference(this, Loop);
        Timeline.Follow(Loop);
        reportedError = false;
        Title = Navigator.Title;
        X11WindowTitle.Set(WindowInfo.Handle, Title); // Linux: the title in UTF-8 too (OpenTK sets only WM_NAME)
        Navigator.Describe(driver.Game);
    }

    internal void StopScene()
    {
        Comparison?.StopReference(this);
        Loop?.Driver.Stop();
        Loop = null;
    }

    /// <summary>One tick of the window's clock: the companion's keys, then the game's steps that are due.</summary>
    internal void Tick(double realSeconds)
    {
        if (Loop == null) return;
        HotReload.Tick();
        controls.Handle();
        Loop?.Advance(realSeconds, () => Script != null ? Script.FrameAt(Loop.Frame + 1) : Input.ForGame(hostHasKeys: Navigator.Browsing || Timeline.Typing));
    }

    /// <summary>The game's frame (after the CadetBlue clear), without the overlay.</summary>
    internal void RenderGame()
    {
        int w = ClientSize.Width, h = ClientSize.Height;
        if (Comparison != null) Comparison.Render(this, w, h, RenderChecked, images => Overlay.DrawImages(images, w, h));
        else if (stencil.Needed(Navigator.Scene)) stencil.Render(w, h, () => RenderChecked(Loop!.Driver, Navigator.Scene.Id));
        else RenderChecked(Loop!.Driver, Navigator.Scene.Id);
        Screenshot.SaveIfRequested(w, h);
    }

    internal void DrawOverlay() => Overlay.Draw(Navigator, Status, Notice.Text, ClientSize.Width, ClientSize.Height);

    internal HostStatus Status => new(Loop?.Frame ?? 0, Overlay.Fps, Loop?.Paused ?? false, Loop?.SlowMotion ?? false,
        Comparison?.Describe(), Timeline.Typed, Comparison?.Verdict);

    /// <summary>Renders, then reports a GL error once on the console (or throws it, under <see cref="ThrowGLErrors"/>).</summary>
    void RenderChecked(SceneDriver driver, string what)
    {
        driver.Render();
        try { GLCheck.ThrowIfError($"{what} frame"); }
        catch (GLErrorException) when (ThrowGLErrors) { throw; }
        catch (GLErrorException e) when (!reportedError)
        {
            Console.Error.WriteLine(e.Message);
            reportedError = true;
        }
        catch (GLErrorException) { }
    }
}
