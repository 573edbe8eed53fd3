using System.CommandLine;
using GameApplication.Chapters.C10_Optimization;
using GameFramework;
using GameFramework.Hosting;
using GameFramework.Imaging;

namespace GameApplication.Cli;

/// <summary>
/// `view FILE`: the OBJ viewer scene (1.10.3/1.10.4) on any mesh, in the window, or rendered offscreen
/// to a PNG with --out.
/// </summary>
public static class ViewCommand
{
    public static Command Create()
    {
        var file = new Argument<string>("file") { Description = "The Wavefront OBJ file to show." };
        var output = new Option<string?>("--out") { Description = "Render offscreen to this PNG instead of opening the window." };
        var frame = new Option<int>("--frame") { Description = "Frame to render with --out (updates of 1/60 s; the camera orbits at 30°/s).", DefaultValueFactory = _ => 0 };
        var size = new Option<string>("--size") { Description = "Image size WxH with --out.", DefaultValueFactory = _ => Program.DefaultSize };
        var command = new Command("view", "Show any OBJ file, lit and framed, orbiting (arrow keys turn and tilt).") { file, output, frame, size };
        command.SetAction(r => Run(r.GetValue(file)!, r.GetValue(output), r.GetValue(frame), r.GetValue(size)!));
        return command;
    }

    /// <summary>The viewer as a catalogue-style entry (not in the catalogue: it needs a file).</summary>
    public static SceneInfo Scene(string path) =>
        new("view", "1.10.3", "Loading Meshes", $"OBJ viewer: {Path.GetFileName(path)}", () => new ObjViewer(path), [0],
            "Any OBJ file through the MeshManager, framed by its bounding box.", Keys: "Left/Right turn, Up/Down tilt");

    /// <exception cref="UserError">The file is missing or not valid OBJ, or a bad --frame/--size.</exception>
    static int Run(string path, string? output, int frame, string size)
    {
        string fullPath = Path.GetFullPath(path);
        // Read it once first, so a broken file is reported before any window or context opens.
        ObjLoader.Load(fullPath);
        var scene = Scene(fullPath);
        if (output == null)
        {
            using var window = MainGameWindow.Open(scene);
            Console.WriteLine($"Keys: {scene.Keys}; {MainGameWindow.HostKeys}");
            window.Run(60.0);
            return 0;
        }
        if (frame < 0) throw new UserError($"--frame {frame} is negative");
        var (width, height) = Program.ParseSize(size);
        Png.Write(output, OffscreenHost.RenderFrame(scene.Create, frame, width, height));
        Console.WriteLine(output);
        return 0;
    }
}
