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
                foreach (var error in parsed.Errors) stderr.WriteLine($"error: {ExitCodes.OneLine(error.Message)}");
                stderr.WriteLine("Run with --help for usage.");
                return ExitCodes.Usage;
            }
            return parsed.Invoke(new InvocationConfiguration { EnableDefaultExceptionHandler = false, Output = stdout, Error = stderr });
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
        var frames = new Option<int[]>("--frame") { Description = "Frame to render (repeatable); default: the scene's golden frames." };
        var size = new Option<string>("--size") { Description = "Image size WxH.", DefaultValueFactory = _ => DefaultSize };
        var outDir = new Option<string>("--out") { Description = "Output folder; frames go to DIR/<id>/frame-<N>.png.", DefaultValueFactory = _ => "renders" };
        var render = new Command("render", "Render scenes offscreen (OSMesa) to PNG. `render --all --out Tests/Goldens` re-blesses every golden.")
            { ids, all, frames, size, outDir };
        render.SetAction(r => Render(r.GetValue(ids) ?? [], r.GetValue(all), r.GetValue(frames) ?? [], ParseSize(r.GetValue(size)!), r.GetValue(outDir)!));
        root.Subcommands.Add(render);

        var windowId = new Argument<string?>("id") { Description = "Scene to open (default: the first).", Arity = ArgumentArity.ZeroOrOne };
        var windowFrames = new Option<int?>("--frames") { Description = "Run this many fixed 1/60 s frames, save the last with --screenshot, and exit." };
        var screenshot = new Option<string?>("--screenshot") { Description = "PNG file for the last frame (with --frames)." };
        var window = new Command("window", "Open the window on a scene.") { windowId, windowFrames, screenshot };
        window.SetAction(r => Window(r.GetValue(windowId), r.GetValue(windowFrames), r.GetValue(screenshot)));
        root.Subcommands.Add(window);

        var info = new Command("info", "Print GL vendor, renderer and version of the offscreen context.");
        info.SetAction(_ => Info());
        root.Subcommands.Add(info);
        root.Subcommands.Add(Cli.CheckCommand.Build());
        root.Subcommands.Add(Grading.CheckWorker.Build());
        root.Subcommands.Add(Cli.GalleryCommand.Build());
        root.Subcommands.Add(Cli.DocsCommand.Build());
        root.Subcommands.Add(Cli.ObjInfoCommand.Create());
        root.Subcommands.Add(Cli.ViewCommand.Create());
        root.Subcommands.Add(Cli.BenchCommand.Create());
        return root;
    }

    public static string FormatListLine(SceneInfo s) => $"{s.Id,-32}  {s.Section,-8}  {s.Title}{(s.IsExercise ? "  *exercise" : "")}";

    /// <exception cref="UserError">Not of the form WxH with positive numbers.</exception>
    public static (int Width, int Height) ParseSize(string text)
    {
        var parts = text.ToLowerInvariant().Split('x');
        if (parts.Length == 2 && int.TryParse(parts[0], out int w) && int.TryParse(parts[1], out int h))
        {
            OffscreenContext.CheckSize(w, h);
            return (w, h);
        }
        throw new UserError($"--size '{text}' is not WxH (for example {DefaultSize})");
    }

    static int Render(string[] ids, bool all, int[] frames, (int Width, int Height) size, string outDir)
    {
        if (all == ids.Length > 0) throw new UserError("give scene ids or --all (not both, not neither)");
        var scenes = all ? SceneCatalog.All.ToList() : ids.Select(SceneCatalog.Find).ToList();
        foreach (var frame in frames)
            if (frame < 0) throw new UserError($"--frame {frame} is negative");
        using var progress = new Progress("render", scenes.Sum(s => (frames.Length > 0 ? frames : s.GoldenFrames).Distinct().Count()));
        // One scene after the other on this thread, llvmpipe's own threads rasterising: neither rendering scenes on
        // several threads nor encoding the PNGs beside the rendering was faster on the 2-core machine (docs/benchmarks.md).
        foreach (var scene in scenes)
        {
            var wanted = frames.Length > 0 ? frames : scene.GoldenFrames;
            progress.Working(scene.Id);
            foreach (var (frame, image) in OffscreenHost.Render(scene.Create, wanted, size.Width, size.Height, scene.Script))
            {
                var path = Path.Combine(outDir, scene.Id, $"frame-{frame}.png");
                Png.Write(path, image);
                progress.Step(path);
            }
        }
        return 0;
    }

    static int Window(string? id, int? frames, string? screenshot)
    {
        var scene = id == null ? SceneCatalog.All[0] : SceneCatalog.Find(id);
        if (frames == null) return RunWindow(scene);
        if (frames < 1) throw new UserError($"--frames {frames} must be at least 1");
        if (screenshot == null) throw new UserError("--frames needs --screenshot FILE");
        using var window = MainGameWindow.Open(scene);
        var image = window.RunFrames(frames.Value, null);
        Png.Write(screenshot, image);
        Console.WriteLine(screenshot);
        return 0;
    }

    static int RunWindow(SceneInfo scene)
    {
        using var window = MainGameWindow.Open(scene);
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
