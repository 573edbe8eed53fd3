using System.CommandLine;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using GameHosting.Native;
using GameHosting.Imaging;

namespace GameApplication.Cli;

/// <summary>`render`: scenes rendered offscreen (OSMesa) to PNG, the frames CI compares with the goldens.</summary>
public static class RenderCommand
{
    public static Command Build()
    {
        var ids = new Argument<string[]>("ids") { Description = "Scene ids (see `list`).", Arity = ArgumentArity.ZeroOrMore };
        var all = new Option<bool>("--all") { Description = "Render every scene." };
        var frames = OptionValues.Ints("--frame", "Frame to render (repeatable); default: the scene's golden frames", 0, OptionValues.MaxFrame);
        var size = new Option<string>("--size") { Description = "Image size WxH.", DefaultValueFactory = _ => OptionValues.DefaultSize };
        var outDir = new Option<string>("--out") { Description = "Output folder; frames go to DIR/<id>/frame-<N>.png.", DefaultValueFactory = _ => "renders" };
        var compression = new Option<PngCompression>("--compression")
        {
            Description = "PNG compression: fast (zlib level 1) or small (level 6, for goldens: 0.55x the bytes, about 3x the time); the pixels are the same.",
            DefaultValueFactory = _ => PngCompression.Fast,
        };
        var command = new Command("render", "Render scenes offscreen (OSMesa on Linux, a hidden WGL window on Windows) to PNG. `render --all --out Tests/Goldens --compression small` re-blesses every golden.")
            { ids, all, frames, size, outDir, compression };
        command.SetAction(r => Run(r.GetValue(ids) ?? [], r.GetValue(all), r.GetValue(frames) ?? [], OptionValues.Size(r.GetValue(size)!),
            r.GetValue(outDir)!, r.GetValue(compression), r.InvocationConfiguration.Output));
        return command;
    }

    /// <exception cref="UserError">Neither ids nor --all (or both), an unknown id, an unwritable --out.</exception>
    static int Run(string[] ids, bool all, int[] frames, (int Width, int Height) size, string outDir, PngCompression compression, TextWriter stdout)
    {
        if (all == ids.Length > 0) throw new UserError("give scene ids or --all (not both, not neither)");
        var scenes = all ? SceneCatalog.All.ToList() : ids.Select(SceneCatalog.Find).ToList();
        OptionValues.CheckOutput("--out", outDir, isFolder: true);
        using var progress = new Progress("render", scenes.Sum(s => (frames.Length > 0 ? frames : s.GoldenFrames).Distinct().Count()), stdout);
        // One scene after the other on this thread, llvmpipe's own threads rasterising: neither rendering scenes on
        // several threads nor encoding the PNGs beside the rendering was faster on the 2-core machine (docs/benchmarks.md).
        // Each frame is written as it comes, from the one buffer the host reads every frame into: memory stays flat
        // however many frames are asked for.
        foreach (var scene in scenes)
        {
            var wanted = frames.Length > 0 ? frames : scene.GoldenFrames;
            progress.Working(scene.Id);
            OffscreenHost.RenderEach(scene.Create, wanted, size.Width, size.Height, (frame, image) =>
            {
                var path = Path.Combine(outDir, scene.Id, $"frame-{frame}.png");
                PngWriter.Write(path, image, compression);
                progress.Step(path);
            }, scene.Script, scene.EveryFrame);
        }
        return 0;
    }
}
