using System.CommandLine;
using GameFramework;

namespace GameApplication.Cli;

/// <summary>`obj-info FILE`: what the OBJ loader of book section 1.10 makes of a file, without any GL.</summary>
public static class ObjInfoCommand
{
    public static Command Build()
    {
        var file = new Argument<string>("file") { Description = "The Wavefront OBJ file to read." };
        var command = new Command("obj-info", "Print the vertex and triangle counts of an OBJ file (a broken file: the error, exit code 2).") { file };
        command.SetAction(r => Run(r.GetValue(file)!, r.InvocationConfiguration.Output, r.InvocationConfiguration.Error));
        return command;
    }

    /// <summary>
    /// Reads an OBJ file for a command and writes the loader's warnings (statements skipped, geometry not drawn,
    /// attributes filled in) to <paramref name="stderr"/>, one line each, as <c>warning: file:line: …</c>. A warning
    /// never changes the exit code.
    /// </summary>
    /// <exception cref="FileNotFoundException">The file is missing.</exception>
    /// <exception cref="InvalidDataException">The file is not valid OBJ (file and line named).</exception>
    public static ObjMesh Read(string path, TextWriter stderr)
    {
        var mesh = ObjLoader.Load(path);
        foreach (var warning in mesh.Warnings) stderr.WriteLine("warning: " + ExitCodes.OneLine(warning));
        return mesh;
    }

    /// <summary>The counts of a file; a file without faces is valid OBJ (points, lines or nothing) and its counts are
    /// the answer, so it exits 0 with a warning that there is nothing to draw.</summary>
    /// <exception cref="UserError">The file is missing or not valid OBJ.</exception>
    static int Run(string path, TextWriter stdout, TextWriter stderr)
    {
        var mesh = Read(path, stderr);
        if (mesh.TriangleCount == 0) stderr.WriteLine($"warning: {ExitCodes.OneLine(path)}: no faces: nothing to draw");
        stdout.WriteLine($"{path}:");
        stdout.WriteLine($"  vertices:            {mesh.VertexCount}");
        stdout.WriteLine($"  triangles:           {mesh.TriangleCount} (from {mesh.FaceCount} faces)");
        stdout.WriteLine($"  normals:             {mesh.NormalCount}{(mesh.HasNormals ? "" : " (faces use none)")}");
        stdout.WriteLine($"  texture coordinates: {mesh.TexCoordCount}{(mesh.HasTexCoords ? "" : " (faces use none)")}");
        stdout.WriteLine($"  drawn vertices:      {mesh.TriangleCount * 3} (flattened for DrawArrays)");
        return 0;
    }
}
