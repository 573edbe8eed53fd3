using System.CommandLine;
using GameApplication.Chapters.C10_Optimization;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using GameHosting.Imaging;

namespace GameApplication.Cli;

/// <summary>
/// `view FILE`: the OBJ viewer scene (1.10.3/1.10.4) on any mesh, in the window, or rendered offscreen
/// to a PNG with --out.
/// </summary>
public static class ViewCommand
{
    public static Command Build()
    {
        var file = new Argument<string>("file") { Description = "The Wavefront OBJ file to show." };
        var output = new Option<string?>("--out") { Description = "Render offscreen to this PNG instead of opening the window." };
        var frame = OptionValues.Int("--frame", "Frame to render with --out (updates of 1/60 s; the camera orbits at 30°/s)", 0, OptionValues.MaxFrame, 0);
        var size = new Option<string>("--size") { Description = "Image size WxH with --out.", DefaultValueFactory = _ => OptionValues.DefaultSize };
        var command = new Command("view", "Show any OBJ file, lit and framed, orbiting (arrow keys turn and tilt).") { file, output, frame, size };
        command.SetAction(r => Run(r.GetValue(file)!, r.GetValue(output), r.GetValue(frame), r.GetValue(size)!, r.InvocationConfiguration.Output, r.InvocationConfiguration.Error));
        return command;
    }

    /// <summary>The viewer as a catalogue-style entry (not in the catalogue: it needs a file).</summary>
    /// <param name="mesh">The file already read, framed (<see cref="Framed"/>); null: the scene reads it.</param>
    public static SceneInfo Scene(string path, ObjMesh? mesh = null) =>
        new("view", "1.10.3", "Loading Meshes", $"OBJ viewer: {Path.GetFileName(path)}", () => new ObjViewer(path, mesh), [0],
            "Any OBJ file through the MeshManager, framed by its bounding box, from its front (+Z) first; a file without normals is shaded by normals smoothed by angle.", Keys: "Left/Right turn, Up/Down tilt");

    /// <exception cref="UserError">A bad --out or --size, or a file without faces (there is nothing to show: no window
    /// opens and no PNG is written, rather than a blank one).</exception>
    /// <exception cref="InvalidDataException">The file is not valid OBJ (file and line named).</exception>
    static int Run(string path, string? output, int frame, string size, TextWriter stdout, TextWriter stderr)
    {
        if (output != null) OptionValues.CheckOutput("--out", output, isFolder: false);
        var (width, height) = OptionValues.Size(size);
        string fullPath = Path.GetFullPath(path);
        // Read once, here, so a broken file is reported before any window or context opens; the scene uses this copy.
        var mesh = ObjInfoCommand.Read(path, stderr);
        if (mesh.TriangleCount == 0)
            throw new UserError($"{path}: no faces to show ({mesh.VertexCount} vertices, 0 triangles)");
        var scene = Scene(fullPath, Framed(mesh));
        if (output == null)
        {
            using var window = MainGameWindow.Open(scene);
            stdout.WriteLine($"Keys: {scene.Keys}; {WindowExtras.HostControls.KeysLine}");
            window.Run(60.0);
            return 0;
        }
        PngWriter.Write(output, OffscreenHost.RenderFrame(scene.Create, frame, width, height));
        stdout.WriteLine(output);
        return 0;
    }

    /// <summary>
    /// The mesh moved and scaled, in double precision, into the sphere of radius 1 around the origin, so the viewer's
    /// camera and projection are built from numbers near 1 whatever the file's coordinates: a mesh 1e-30 across and
    /// one 1e38 across look the same. The shape is unchanged (a uniform scale keeps the normals).
    /// </summary>
    /// <exception cref="InvalidDataException">A coordinate is not finite.</exception>
    public static ObjMesh Framed(ObjMesh mesh)
    {
        var p = mesh.Positions;
        if (p.Length == 0) return mesh;
        double[] min = [double.MaxValue, double.MaxValue, double.MaxValue], max = [double.MinValue, double.MinValue, double.MinValue];
        for (int i = 0; i < p.Length; i++)
        {
            if (!float.IsFinite(p[i])) throw new InvalidDataException($"the mesh has a coordinate that is not finite ({p[i]})");
            min[i % 3] = Math.Min(min[i % 3], p[i]);
            max[i % 3] = Math.Max(max[i % 3], p[i]);
        }
        double[] centre = [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2];
        double radius = Math.Sqrt(Enumerable.Range(0, 3).Sum(k => (max[k] - min[k]) * (max[k] - min[k]))) / 2;
        double scale = radius > 0 ? 1 / radius : 1;
        var positions = new float[p.Length];
        for (int i = 0; i < p.Length; i++) positions[i] = (float)((p[i] - centre[i % 3]) * scale);
        return mesh with { Positions = positions };
    }
}
