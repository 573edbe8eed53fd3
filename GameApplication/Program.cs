using System.CommandLine;
using System.Globalization;
using GameApplication.Cli;
using GameFramework;
using GameFramework.Hosting;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;

namespace GameApplication;

/// <summary>
/// The companion's command line. No arguments opens the chapter browser window on the first scene.
/// User errors exit 2, a missing system piece (libOSMesa, X display) exits 1, both with one line on stderr.
/// </summary>
public static class Program
{
    public const string DefaultSize = "800x600";

    [STAThread]
    public static int Main(string[] args)
    {
        // What a student, an instructor or CI reads never depends on the machine's locale (LANG=de_DE
        // would print 98,750 % and parse 0,5).
        CultureInfo.DefaultThreadCurrentCulture = CultureInfo.DefaultThreadCurrentUICulture = CultureInfo.InvariantCulture;
        CultureInfo.CurrentCulture = CultureInfo.CurrentUICulture = CultureInfo.InvariantCulture;
        Interrupt.Install();
        return Run(args, Console.Out, Console.Error);
    }

    /// <summary>Parses and runs one command line; the library's exceptions become one line on <paramref name="stderr"/> and an exit code.</summary>
    public static int Run(string[] args, TextWriter stdout, TextWriter stderr)
    {
        try
        {
            var parsed = BuildCommands().Parse(args);
            if (parsed.Errors.Count > 0)
            {
                // One line per mistake, naming the option and the value; --help is there for the rest.
                foreach (var error in parsed.Errors) stderr.WriteLine($"error: {ExitCodes.OneLine(error.Message)}");
                return ExitCodes.Usage;
            }
            // Ctrl+C is Interrupt's (it stops every command at once), not System.CommandLine's (which only cancels a token).
            return parsed.Invoke(new InvocationConfiguration { EnableDefaultExceptionHandler = false, ProcessTerminationTimeout = null, Output = stdout, Error = stderr });
        }
        catch (Exception e) when (ExitCodes.Of(e) is int code)
        {
            stderr.WriteLine(ExitCodes.Line(e));
            return code;
        }
    }

    static RootCommand BuildCommands()
    {
        var root = new RootCommand("OpenGL1X: the book's legacy OpenGL demos, in a window or rendered offscreen.");
        root.SetAction(_ => RunWindow(SceneCatalog.All[0]));

        var list = new Command("list", "List every scene: id, book section, title (* marks an exercise).");
        list.SetAction(_ => { foreach (var s in SceneCatalog.All) Console.WriteLine(FormatListLine(s)); return 0; });
        root.Subcommands.Add(list);

        var ids = new Argument<string[]>("ids") { Description = "Scene ids (see `list`).", Arity = ArgumentArity.ZeroOrMore };
        var all = new Option<bool>("--all") { Description = "Render every scene." };
        var frames = OptionValues.Ints("--frame", "Frame to render (repeatable); default: the scene's golden frames", 0, OptionValues.MaxFrame);
        var size = new Option<string>("--size") { Description = "Image size WxH.", DefaultValueFactory = _ => DefaultSize };
        var outDir = new Option<string>("--out") { Description = "Output folder; frames go to DIR/<id>/frame-<N>.png.", DefaultValueFactory = _ => "renders" };
        var render = new Command("render", "Render scenes offscreen (OSMesa) to PNG. `render --all --out Tests/Goldens` re-blesses every golden.")
            { ids, all, frames, size, outDir };
        render.SetAction(r => Render(r.GetValue(ids) ?? [], r.GetValue(all), r.GetValue(frames) ?? [], ParseSize(r.GetValue(size)!), r.GetValue(outDir)!));
        root.Subcommands.Add(render);

        var windowId = new Argument<string?>("id") { Description = "Scene to open (default: the first).", Arity = ArgumentArity.ZeroOrOne };
        var windowFrames = OptionValues.OptionalInt("--frames", "Run this many fixed 1/60 s frames, save the last with --screenshot, and exit", 1, OptionValues.MaxFrame);
        var screenshot = new Option<string?>("--screenshot") { Description = "PNG file for the last frame (with --frames)." };
        var windowAssembly = new Option<string?>("--assembly") { Description = "An exercise: the student's .dll with its [Exercise(\"<id>\")] class, shown against the reference (F6 flips, F7 side by side / diff)." };
        var windowStudent = new Option<bool>("--student") { Description = "An exercise: the in-tree starter of GameApplication/Exercises against the reference." };
        var view = new Option<string>("--view") { Description = "With --frames on an exercise: student, reference, side or diff.", DefaultValueFactory = _ => "student" };
        var window = new Command("window", "Open the window on a scene, or on an exercise with the student's scene against the reference.")
            { windowId, windowFrames, screenshot, windowAssembly, windowStudent, view };
        window.SetAction(r => Window(r.GetValue(windowId), r.GetValue(windowFrames), r.GetValue(screenshot),
            r.GetValue(windowAssembly), r.GetValue(windowStudent), Overlay.Comparison.ParseView(r.GetValue(view)!)));
        root.Subcommands.Add(window);

        var info = new Command("info", "Print GL vendor, renderer and version of the offscreen context.");
        info.SetAction(_ => Info());
        root.Subcommands.Add(info);
        root.Subcommands.Add(Cli.CheckCommand.Build());
        root.Subcommands.Add(Grading.CheckWorker.Build());
        root.Subcommands.Add(Cli.GalleryCommand.Build());
        root.Subcommands.Add(Cli.DocsCommand.Build());
        root.Subcommands.Add(Cli.ObjInfoCommand.Build());
        root.Subcommands.Add(Cli.ViewCommand.Build());
        root.Subcommands.Add(Cli.BenchCommand.Build());
        return root;
    }

    public static string FormatListLine(SceneInfo s) => $"{s.Id,-32}  {s.Section,-8}  {s.Title}{(s.IsExercise ? "  *exercise" : "")}";

    /// <exception cref="UserError">Not of the form WxH with sides in 1..<see cref="OffscreenContext.MaxSize"/>.</exception>
    public static (int Width, int Height) ParseSize(string text)
    {
        var parts = text.ToLowerInvariant().Split('x');
        if (parts.Length == 2 && int.TryParse(parts[0], NumberStyles.None, CultureInfo.InvariantCulture, out int w)
            && int.TryParse(parts[1], NumberStyles.None, CultureInfo.InvariantCulture, out int h))
        {
            if (w < 1 || h < 1 || w > OffscreenContext.MaxSize || h > OffscreenContext.MaxSize)
                throw new UserError($"--size {text}: width and height must be 1..{OffscreenContext.MaxSize}");
            return (w, h);
        }
        throw new UserError($"--size '{ExitCodes.OneLine(text)}' is not WxH (for example {DefaultSize})");
    }

    static int Render(string[] ids, bool all, int[] frames, (int Width, int Height) size, string outDir)
    {
        if (all == ids.Length > 0) throw new UserError("give scene ids or --all (not both, not neither)");
        var scenes = all ? SceneCatalog.All.ToList() : ids.Select(SceneCatalog.Find).ToList();
        OptionValues.CheckOutput("--out", outDir, isFolder: true);
        using var progress = new Progress("render", scenes.Sum(s => (frames.Length > 0 ? frames : s.GoldenFrames).Distinct().Count()));
        // One scene after the other on this thread, llvmpipe's own threads rasterising: neither rendering scenes on
        // several threads nor encoding the PNGs beside the rendering was faster on the 2-core machine (docs/benchmarks.md).
        foreach (var scene in scenes)
        {
            var wanted = frames.Length > 0 ? frames : scene.GoldenFrames;
            progress.Working(scene.Id);
            foreach (var (frame, image) in OffscreenHost.Render(scene.Create, wanted, size.Width, size.Height, scene.Script, scene.EveryFrame))
            {
                var path = Path.Combine(outDir, scene.Id, $"frame-{frame}.png");
                Png.Write(path, image);
                progress.Step(path);
            }
        }
        return 0;
    }

    static int Window(string? id, int? frames, string? screenshot, string? assemblyPath, bool student, Overlay.CompareView view)
    {
        var scene = id == null ? SceneCatalog.All[0] : SceneCatalog.Find(id);
        bool compare = assemblyPath != null || student;
        if (compare && !scene.IsExercise) throw new UserError($"'{scene.Id}' is a demo, not an exercise: --assembly and --student compare an exercise with its reference");
        if (screenshot != null) OptionValues.CheckOutput("--screenshot", screenshot, isFolder: false);
        if (frames == null && screenshot != null) throw new UserError("--screenshot needs --frames N (the frame to save)");
        if (frames != null && screenshot == null) throw new UserError("--frames needs --screenshot FILE");
        MainGameWindow Open()
        {
            if (!compare) return MainGameWindow.Open(scene);
            var discovery = new Grading.ExerciseDiscovery(assemblyPath != null ? Grading.ExerciseDiscovery.LoadAssembly(assemblyPath) : Cli.CheckCommand.StarterAssembly);
            return MainGameWindow.OpenComparison(scene, discovery.Find(scene.Id));
        }
        if (frames == null) return RunWindow(Open());
        using var window = Open();
        var image = window.RunFrames(frames.Value, null, view);
        Png.Write(screenshot!, image);
        Console.WriteLine(screenshot);
        return 0;
    }

    static int RunWindow(SceneInfo scene) => RunWindow(MainGameWindow.Open(scene));

    static int RunWindow(MainGameWindow opened)
    {
        using var window = opened;
        Console.WriteLine($"Keys: {MainGameWindow.HostKeys}");
        window.Run(60.0);
        return 0;
    }

    static int Info()
    {
        using var context = new OffscreenContext(1, 1);
        Console.WriteLine($"vendor:   {GL.GetString(StringName.Vendor)}");
        Console.WriteLine($"renderer: {GL.GetString(StringName.Renderer)}");
        Console.WriteLine($"version:  {GL.GetString(StringName.Version)}");
        Console.WriteLine($"accumulation buffer: {(context.AccumulationBits > 0 ? $"{context.AccumulationBits} bits per channel" : "none")}");
        return 0;
    }
}
