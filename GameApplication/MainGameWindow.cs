using System.Drawing;
using GameApplication.Overlay;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using OpenTK;
using OpenTK.Graphics;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;
using GameHosting.Imaging;

namespace GameApplication;

/// <summary>
/// The window of book section 1.3: 800x600, CadetBlue clear, callbacks forwarded to the current
/// <see cref="Game"/>, Alt+Enter fullscreen. The companion adds stepping through the scene catalogue, a help
/// overlay and scene browser drawn in GL, and pause, single step and slow motion on the one fixed-step loop
/// the offscreen host uses too, so the window's frame N is the offscreen frame N.
/// </summary>
public sealed class MainGameWindow : GameWindow
{
    public const int DefaultWidth = 800, DefaultHeight = 600;

    /// <summary>Global reference, as in the book.</summary>
    public static MainGameWindow? Window { get; private set; }
    public static bool IsFullscreen { get; private set; }

    /// <summary>
    /// The window's own keys. None is a key a catalogue scene reads (Space, letters, arrows belong to scenes;
    /// a test checks every scene's Keys), except Right, which steps only while paused, when no scene sees input.
    /// </summary>
    public static readonly IReadOnlyList<(string Keys, string Does)> HostKeyTable =
    [
        ("F1", "help overlay on/off"),
        ("F2 or Tab", "scene browser (type to filter)"),
        ("F3 or Pause", "pause/resume the scene's Update"),
        (". or Right", "paused: one 1/60 s step"),
        ("F4", "slow motion (x0.25) on/off"),
        ("PageDown/PageUp", "next/previous scene"),
        ("Ctrl+PageDown/PageUp", "next/previous chapter"),
        ("F5", "restart the scene"),
        ("F6", "exercise: student / reference"),
        ("F7", "exercise: side by side, diff, single"),
        ("F12", "save a screenshot"),
        ("Alt+Enter", "fullscreen"),
        ("Escape", "close the browser, or quit"),
    ];

    /// <summary>The keys the window takes for itself, never passed to a scene.</summary>
    public static readonly IReadOnlySet<Key> HostOnlyKeys = new HashSet<Key>
        { Key.F1, Key.F2, Key.Tab, Key.F3, Key.Pause, Key.Period, Key.F4, Key.F5, Key.F6, Key.F7, Key.F12, Key.PageUp, Key.PageDown };

    public static string HostKeys => string.Join(", ", HostKeyTable.Select(k => $"{k.Keys} {k.Does}"));

    readonly HashSet<Key> keysHeld = [];
    readonly HashSet<MouseButton> buttonsHeld = [];
    // Pressed since the host's last look / the scene's last step, so a tap released before either still counts once.
    readonly HashSet<Key> hostTapped = [], sceneTapped = [];
    readonly HashSet<MouseButton> buttonsTapped = [];
    readonly Queue<char> typed = new();
    readonly InputManager hostInput = new();
    int mouseX, mouseY;
    int sceneIndex;
    FixedStepLoop? loop;
    bool reportedError;
    InputScript? sceneScript; // scripted scene input (RunFrames) instead of the keyboard

    readonly OverlayText overlay = new();
    readonly SceneBrowser browser = new(SceneCatalog.All);
    bool showingHelp, browsing;
    double fps;
    Comparison? comparison; // an exercise: the student's scene and the reference, in step
    // The offscreen context's buffers: 24-bit depth, 8-bit stencil (1.11's shadows and mirror), no
    // multisampling, a 16-bit accumulation buffer (1.11's motion blur), so both hosts show the same frame.
    static readonly GraphicsMode Mode = new(new ColorFormat(8, 8, 8, 8), 24, 8, 0, new ColorFormat(16, 16, 16, 16));

    MainGameWindow(int sceneIndex)
        : base(DefaultWidth, DefaultHeight, Mode, "Game Name")
    {
        this.sceneIndex = sceneIndex;
        VSync = VSyncMode.On; // on by default, but take no chances
        Load += (_, _) => StartScene();
        UpdateFrame += (_, e) => Tick(e.Time);
        RenderFrame += (_, e) =>
        {
            if (e.Time > 0) fps = fps == 0 ? 1 / e.Time : fps * 0.9 + 0.1 / e.Time;
            RenderScene();
            SwapBuffers();
        };
        Unload += (_, _) => { StopScene(); DeleteStencilTarget(); overlay.Dispose(); comparison?.ReferenceContext?.Dispose(); };
        KeyDown += (_, e) => { keysHeld.Add(e.Key); hostTapped.Add(e.Key); sceneTapped.Add(e.Key); };
        KeyUp += (_, e) => keysHeld.Remove(e.Key);
        KeyPress += (_, e) => typed.Enqueue(e.KeyChar);
        MouseDown += (_, e) => { buttonsHeld.Add(e.Button); buttonsTapped.Add(e.Button); };
        MouseUp += (_, e) => buttonsHeld.Remove(e.Button);
        MouseMove += (_, e) => (mouseX, mouseY) = (e.X, e.Y);
    }

    // A scene that is not in the catalogue (the OBJ viewer of `view FILE`), shown until PageUp/PageDown.
    SceneInfo? outsideScene;

    SceneInfo Scene => outsideScene ?? SceneCatalog.All[sceneIndex];

    string? CataloguePosition => outsideScene == null ? $"{sceneIndex + 1}/{SceneCatalog.All.Count}" : null;

    /// <summary>"1.4.9 Quadrilaterals and Polygons — Sample (2/15)", as the window title.</summary>
    string SceneTitle => $"{Scene.Section} {Scene.SectionTitle} — {Scene.Title}" +
        (CataloguePosition != null ? $" ({CataloguePosition})" : "") + "   [F1: help, F2: scenes]";

    public HostStatus Status => new(loop?.Frame ?? 0, fps, loop?.Paused ?? false, loop?.SlowMotion ?? false, comparison?.Describe());

    /// <summary>Opens the window on an exercise with the student's scene and the reference in step (F6 flips, F7 side by side / diff).</summary>
    public static MainGameWindow OpenComparison(SceneInfo exercise, GradingWorker.ExerciseImplementation student)
    {
        if (student.Create == null) throw new UserError(student.Problem ?? $"no scene for {exercise.Id}");
        var window = Open(exercise);
        window.comparison = new Comparison(exercise, student);
        return window;
    }

    /// <summary>Opens the window; fails with an <see cref="EnvironmentError"/> when there is no display (Linux: no X display).</summary>
    public static MainGameWindow Open(SceneInfo scene)
    {
        // Linux windows are X11 windows; Windows always has its desktop.
        bool x11 = OperatingSystem.IsLinux();
        if (x11 && string.IsNullOrEmpty(Environment.GetEnvironmentVariable("DISPLAY")))
            throw new EnvironmentError("no X display: DISPLAY is not set (on a headless machine use `xvfb-run -a`, from `sudo apt-get install xvfb xauth`; or render offscreen with `render`)");
        GameHosting.Native.OpenTKNative.Install();
        try
        {
            int index = SceneCatalog.IndexOf(scene);
            Window = new MainGameWindow(Math.Max(index, 0)) { outsideScene = index < 0 ? scene : null };
            return Window;
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            throw new EnvironmentError($"cannot open a GL window{(x11 ? $" on DISPLAY={Environment.GetEnvironmentVariable("DISPLAY")}" : "")}: {e.Message}");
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
        loop?.Driver.Resize(drawingArea.Width, drawingArea.Height);
        if (comparison?.Reference is { } reference)
        {
            Activate(reference: true);
            reference.Resize(drawingArea.Width, drawingArea.Height);
            Activate(reference: false);
        }
    }

    void StartScene()
    {
        bool paused = loop?.Paused ?? false, slow = loop?.SlowMotion ?? false; // kept across scene switches
        Activate(reference: false);
        windowHasStencil ??= GL.GetInteger(GetPName.StencilBits) > 0; // the visual's, fixed for the window's life
        var driver = new SceneDriver(comparison?.Student.Create!() ?? Scene.Create());
        driver.Start(ClientSize.Width, ClientSize.Height);
        loop = new FixedStepLoop(driver) { Paused = paused, SlowMotion = slow };
        if (comparison != null) StartReference();
        reportedError = false;
        Title = SceneTitle;
        X11WindowTitle.Set(WindowInfo.Handle, Title); // Linux: the title in UTF-8 too (OpenTK sets only WM_NAME)
        Console.WriteLine($"{Scene.Section} {Scene.Title}: {Scene.Teaches}" + (Scene.Keys.Length > 0 ? $" Keys: {Scene.Keys}" : ""));
        Console.WriteLine(SceneSource.Describe(Scene, driver.Game.GetType()));
    }

    void StopScene()
    {
        if (comparison?.Reference is { } reference)
        {
            Activate(reference: true);
            reference.Stop();
            comparison.Reference = null;
            Activate(reference: false);
        }
        loop?.Driver.Stop();
        loop = null;
    }

    /// <summary>The reference in a second GL context on this window, updated after every step of the student's.</summary>
    void StartReference()
    {
        var c = comparison!;
        c.ReferenceContext ??= new GraphicsContext(Mode, WindowInfo);
        Activate(reference: true);
        var reference = new SceneDriver(c.Exercise.Create());
        reference.Start(ClientSize.Width, ClientSize.Height);
        c.Reference = reference;
        Activate(reference: false);
        loop!.Stepped += input =>
        {
            Activate(reference: true);
            reference.Update(FixedStepLoop.Timestep, input);
            Activate(reference: false);
        };
        Console.WriteLine($"  student: {c.Student.Name}; F6 flips to the reference, F7 shows both side by side or their diff");
    }

    /// <summary>Makes the student's (the window's own) or the reference's context current, with its texture and mesh managers.</summary>
    void Activate(bool reference)
    {
        if (comparison == null) return;
        if (reference) comparison.ReferenceContext!.MakeCurrent(WindowInfo);
        else MakeCurrent();
        TextureManager.Use(reference ? comparison.ReferenceTextures : comparison.StudentTextures);
        MeshManager.Use(reference ? comparison.ReferenceMeshes : comparison.StudentMeshes);
    }

    void SwitchTo(int index)
    {
        StopScene();
        if (index != sceneIndex) outsideScene = null;
        sceneIndex = (index % SceneCatalog.All.Count + SceneCatalog.All.Count) % SceneCatalog.All.Count;
        StartScene();
    }

    /// <summary>What the keyboard and mouse look like now, with the keys tapped since <paramref name="tapped"/> was last drained.</summary>
    InputFrame Snapshot(HashSet<Key> tapped, bool forScene)
    {
        var frame = new InputFrame { MouseX = mouseX, MouseY = mouseY };
        frame.Keys.UnionWith(keysHeld);
        frame.Keys.UnionWith(tapped);
        tapped.Clear();
        if (forScene)
        {
            frame.Keys.ExceptWith(HostOnlyKeys);
            frame.Buttons.UnionWith(buttonsHeld);
            frame.Buttons.UnionWith(buttonsTapped);
            buttonsTapped.Clear();
        }
        return frame;
    }

    /// <summary>The input of the scene's next step: the script's, or the keyboard's (nothing while the browser has it).</summary>
    InputFrame NextSceneInput()
    {
        if (sceneScript != null) return sceneScript.FrameAt(loop!.Frame + 1);
        var frame = Snapshot(sceneTapped, forScene: true);
        return browsing ? new InputFrame { MouseX = frame.MouseX, MouseY = frame.MouseY } : frame;
    }

    /// <summary>One tick of the window's clock: the host reads its keys, then the loop runs the steps that are due.</summary>
    void Tick(double realSeconds)
    {
        if (loop == null) return;
        hostInput.Update(Snapshot(hostTapped, forScene: false));
        HandleHostKeys();
        loop?.Advance(realSeconds, NextSceneInput);
    }

    void HandleHostKeys()
    {
        var input = hostInput;
        bool alt = input.KeyDown(Key.AltLeft) || input.KeyDown(Key.AltRight);
        bool ctrl = input.KeyDown(Key.ControlLeft) || input.KeyDown(Key.ControlRight);
        var chars = typed.ToArray();
        typed.Clear();
        if (browsing)
        {
            HandleBrowserKeys(input, chars);
            return;
        }
        if (alt && input.KeyPressed(Key.Enter)) ToggleFullscreen();
        else if (input.KeyPressed(Key.Escape)) Exit();
        else if (comparison != null && input.KeyPressed(Key.F6)) comparison.Flip();
        else if (comparison != null && input.KeyPressed(Key.F7)) comparison.NextLayout();
        else if (comparison != null && (input.KeyPressed(Key.PageDown) || input.KeyPressed(Key.PageUp) || input.KeyPressed(Key.F2) || input.KeyPressed(Key.Tab)))
            Console.WriteLine("comparing an exercise: other scenes are not available in this window (F5 restarts both)");
        else if (input.KeyPressed(Key.PageDown)) SwitchTo(ctrl ? ChapterStart(+1) : sceneIndex + 1);
        else if (input.KeyPressed(Key.PageUp)) SwitchTo(ctrl ? ChapterStart(-1) : sceneIndex - 1);
        else if (input.KeyPressed(Key.F5)) SwitchTo(sceneIndex);
        else if (input.KeyPressed(Key.F1)) showingHelp = !showingHelp;
        else if (input.KeyPressed(Key.F2) || input.KeyPressed(Key.Tab)) OpenBrowser();
        else if (input.KeyPressed(Key.F3) || input.KeyPressed(Key.Pause)) loop!.Paused = !loop.Paused;
        else if (input.KeyPressed(Key.F4)) loop!.SlowMotion = !loop.SlowMotion;
        else if (input.KeyPressed(Key.Period) || (loop!.Paused && input.KeyPressed(Key.Right))) Step();
        else if (input.KeyPressed(Key.F12)) SaveScreenshotNextFrame = $"screenshot-{Scene.Id}-{DateTime.Now:yyyyMMdd-HHmmss}.png";
    }

    /// <summary>`.`: pauses if running, then advances exactly one fixed step.</summary>
    void Step()
    {
        loop!.Paused = true;
        loop.RequestStep();
    }

    void OpenBrowser()
    {
        browsing = true;
        browser.Open(outsideScene == null ? sceneIndex : -1);
    }

    void HandleBrowserKeys(InputManager input, char[] chars)
    {
        if (input.KeyPressed(Key.Escape) || input.KeyPressed(Key.F2) || input.KeyPressed(Key.Tab)) { browsing = false; return; }
        if (input.KeyPressed(Key.Enter) || input.KeyPressed(Key.KeypadEnter))
        {
            browsing = false;
            if (browser.Highlighted is int chosen) SwitchTo(chosen);
            return;
        }
        if (input.KeyPressed(Key.Up)) browser.Move(-1);
        if (input.KeyPressed(Key.Down)) browser.Move(+1);
        if (input.KeyPressed(Key.PageUp)) browser.Move(-10);
        if (input.KeyPressed(Key.PageDown)) browser.Move(+10);
        if (input.KeyPressed(Key.BackSpace)) browser.Backspace();
        foreach (char c in chars) browser.Type(c);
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
        if (loop == null) return;
        RenderSceneFrame();
        DrawOverlay();
    }

    // OpenTK 2.0 asks GLX for a stencil buffer only together with stereo (X11GraphicsMode.SelectFBConfig adds
    // GLX_STENCIL_SIZE under `if (mode.Stereo)`), so on X11 the window's visual has none. A scene that needs one
    // (SceneInfo.NeedsStencil) is drawn into a framebuffer object of the window's size with a depth-stencil
    // renderbuffer and copied to the window: its own GL calls are the same 1.x calls either way, and its frame
    // equals the offscreen one. The accumulation buffer (motion blur) is the window's own, which an FBO has not.
    int stencilTarget, stencilColor, stencilDepth, stencilTargetWidth, stencilTargetHeight;
    bool? windowHasStencil;

    bool DrawsIntoStencilTarget => Scene.NeedsStencil && comparison == null && windowHasStencil == false;

    void BindStencilTarget(int w, int h)
    {
        if (stencilTarget == 0 || stencilTargetWidth != w || stencilTargetHeight != h)
        {
            DeleteStencilTarget();
            stencilTarget = GL.GenFramebuffer();
            stencilColor = GL.GenRenderbuffer();
            stencilDepth = GL.GenRenderbuffer();
            GL.BindFramebuffer(FramebufferTarget.Framebuffer, stencilTarget);
            GL.BindRenderbuffer(RenderbufferTarget.Renderbuffer, stencilColor);
            GL.RenderbufferStorage(RenderbufferTarget.Renderbuffer, RenderbufferStorage.Rgba8, w, h);
            GL.FramebufferRenderbuffer(FramebufferTarget.Framebuffer, FramebufferAttachment.ColorAttachment0, RenderbufferTarget.Renderbuffer, stencilColor);
            GL.BindRenderbuffer(RenderbufferTarget.Renderbuffer, stencilDepth);
            GL.RenderbufferStorage(RenderbufferTarget.Renderbuffer, RenderbufferStorage.Depth24Stencil8, w, h);
            GL.FramebufferRenderbuffer(FramebufferTarget.Framebuffer, FramebufferAttachment.DepthStencilAttachment, RenderbufferTarget.Renderbuffer, stencilDepth);
            GL.BindRenderbuffer(RenderbufferTarget.Renderbuffer, 0);
            var status = GL.CheckFramebufferStatus(FramebufferTarget.Framebuffer);
            if (status != FramebufferErrorCode.FramebufferComplete)
                throw new InvalidOperationException($"the window has no stencil buffer and a framebuffer object with one is {status}");
            (stencilTargetWidth, stencilTargetHeight) = (w, h);
        }
        GL.BindFramebuffer(FramebufferTarget.Framebuffer, stencilTarget);
    }

    /// <summary>Copies the scene's frame from the stencil target to the window and draws to the window again.</summary>
    void ShowStencilTarget(int w, int h)
    {
        GL.BindFramebuffer(FramebufferTarget.ReadFramebuffer, stencilTarget);
        GL.BindFramebuffer(FramebufferTarget.DrawFramebuffer, 0);
        GL.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, ClearBufferMask.ColorBufferBit, BlitFramebufferFilter.Nearest);
        GL.BindFramebuffer(FramebufferTarget.Framebuffer, 0);
    }

    void DeleteStencilTarget()
    {
        if (stencilTarget == 0) return;
        GL.DeleteFramebuffer(stencilTarget);
        GL.DeleteRenderbuffer(stencilColor);
        GL.DeleteRenderbuffer(stencilDepth);
        stencilTarget = stencilColor = stencilDepth = 0;
    }

    void RenderSceneFrame()
    {
        int w = ClientSize.Width, h = ClientSize.Height;
        var view = comparison?.View ?? CompareView.Student;
        if (DrawsIntoStencilTarget)
        {
            BindStencilTarget(w, h);
            RenderChecked(loop!.Driver, Scene.Id);
            ShowStencilTarget(w, h);
        }
        else if (view != CompareView.Reference) RenderChecked(loop!.Driver, Scene.Id);
        if (view != CompareView.Student)
        {
            var student = view == CompareView.Reference ? null : FrameCapture.Read(w, h);
            Activate(reference: true);
            RenderChecked(comparison!.Reference!, $"{Scene.Id} (reference)");
            var reference = view == CompareView.Reference ? null : FrameCapture.Read(w, h);
            Activate(reference: false);
            if (view == CompareView.Side)
                overlay.DrawImages([(student!, 0, h / 4, 0.5f), (reference!, w / 2, h / 4, 0.5f)], w, h);
            else if (view == CompareView.Diff)
            {
                var diff = ImageDiff.Compare(reference!, student!);
                comparison.DifferingFraction = diff.Fraction;
                overlay.DrawImages([(diff.DiffImage ?? student!, 0, 0, 1f)], w, h);
            }
        }
        // The screenshot is the scene's frame, taken before the overlay is drawn over it.
        if (SaveScreenshotNextFrame != null)
        {
            PngWriter.Write(SaveScreenshotNextFrame, FrameCapture.Read(ClientSize.Width, ClientSize.Height));
            Console.WriteLine($"saved {SaveScreenshotNextFrame}");
            SaveScreenshotNextFrame = null;
        }
    }

    void RenderChecked(SceneDriver driver, string what)
    {
        driver.Render();
        try { GLCheck.ThrowIfError($"{what} frame"); }
        catch (GLErrorException) when (throwGLErrors) { throw; }
        catch (GLErrorException e) when (!reportedError)
        {
            Console.Error.WriteLine(e.Message);
            reportedError = true;
        }
        catch (GLErrorException) { }
    }

    bool throwGLErrors; // RunFrames: every GL error is a failure, not a console line

    void DrawOverlay()
    {
        int w = ClientSize.Width, h = ClientSize.Height;
        if (browsing)
            overlay.Draw(browser.Lines(overlay.Rows(h), overlay.Columns(w), Cli.GalleryCommand.ChapterTitles), w, h);
        else if (showingHelp)
            overlay.Draw(HelpScreen.Lines(Scene, CataloguePosition, Status, HostKeyTable, overlay.Columns(w)), w, h);
        else if (loop!.Paused || loop.SlowMotion || comparison != null)
            overlay.Draw([new OverlayLine(HelpScreen.StatusLine(Status), Color.FromArgb(160, 255, 160))], w, h, atBottom: true);
    }

    /// <summary>
    /// Runs the scene for <paramref name="frames"/> fixed 1/60 s steps the way a student steps it: paused from
    /// the start, then one `.` per frame through the same key handling and loop as the keyboard, with real
    /// time passing in between (which a paused scene must ignore). Each step is rendered, with the paused
    /// status line over it; the last frame is returned as the scene drew it, equal to the offscreen frame of
    /// that number.
    /// </summary>
    public RgbaImage RunFrames(int frames, InputScript? script, CompareView view = CompareView.Student)
    {
        sceneScript = script ?? Scene.Script ?? InputScript.None;
        throwGLErrors = true;
        if (comparison != null) comparison.View = view;
        else if (view != CompareView.Student) throw new UserError("--view needs an exercise with --assembly or --student");
        Visible = true;
        ProcessEvents();
        StartScene();
        GLCheck.ThrowIfError("Initialize and Resize");
        PressHostKey(Key.F3);
        RgbaImage? last = null;
        // Frame 0 is the render before any update, as in the offscreen host.
        for (int i = 0; i <= frames; i++)
        {
            ProcessEvents();
            if (i > 0) PressHostKey(Key.Period);
            if (loop!.Frame != i) throw new InvalidOperationException($"the window is at frame {loop.Frame} after {i} steps");
            RenderSceneFrame();
            GLCheck.ThrowIfError($"rendering frame {i}");
            if (i == frames) last = FrameCapture.Read(ClientSize.Width, ClientSize.Height);
            // The paused status line is drawn over every frame but the captured one comes first: the next
            // frame's equality with the offscreen host shows the overlay left no state behind.
            DrawOverlay();
            GLCheck.ThrowIfError($"the overlay over frame {i}");
            SwapBuffers();
        }
        StopScene();
        sceneScript = null;
        return last!;
    }

    /// <summary>A tap of <paramref name="key"/> as the keyboard would deliver it, then a tick with a quarter second of real time.</summary>
    void PressHostKey(Key key)
    {
        keysHeld.Add(key);
        hostTapped.Add(key);
        Tick(0.25);
        keysHeld.Remove(key);
        Tick(0.25);
    }
}
