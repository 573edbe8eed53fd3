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
        command.SetAction(r => Run(r.GetValue(file)!, r.InvocationConfiguration.Output));
        return command;
    }

    /// <exception cref="UserError">The file is missing or not valid OBJ.</exception>
    static int Run(string path, TextWriter stdout)
    {
        var mesh = ObjLoader.Load(path);
        stdout.WriteLine($"{path}:");
        stdout.WriteLine($"  vertices:            {mesh.VertexCount}");
        stdout.WriteLine($"  triangles:           {mesh.TriangleCount} (from {mesh.FaceCount} faces)");
        stdout.WriteLine($"  normals:             {mesh.NormalCount}{(mesh.HasNormals ? "" : " (faces use none)")}");
        stdout.WriteLine($"  texture coordinates: {mesh.TexCoordCount}{(mesh.HasTexCoords ? "" : " (faces use none)")}");
        stdout.WriteLine($"  drawn vertices:      {mesh.TriangleCount * 3} (flattened for DrawArrays)");
        return 0;
    }
}
