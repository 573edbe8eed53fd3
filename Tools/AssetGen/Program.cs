using GameFramework;

namespace AssetGen;

/// <summary>
/// Regenerates the project's textures and meshes: <c>dotnet run --project Tools/AssetGen -- Assets</c> writes every file
/// into the given folder; <c>--check</c> only compares and exits 1 when a file differs.
/// </summary>
public static class Program
{
    public static int Main(string[] args)
    {
        bool check = args.Contains("--check");
        var folders = args.Where(a => a != "--check").ToArray();
        if (folders.Length != 1)
        {
            Console.Error.WriteLine("usage: AssetGen [--check] ASSETS_FOLDER   (e.g. dotnet run --project Tools/AssetGen -- Assets)");
            return 2;
        }
        try
        {
            int differing = 0;
            foreach (var (name, bytes) in Assets.All())
            {
                var path = Path.Combine(folders[0], name);
                if (check)
                {
                    bool same = File.Exists(path) && File.ReadAllBytes(path).AsSpan().SequenceEqual(bytes);
                    if (!same) differing++;
                    Console.WriteLine($"{(same ? "same" : "DIFFERS")}  {path}");
                    continue;
                }
                Directory.CreateDirectory(Path.GetDirectoryName(path)!);
                File.WriteAllBytes(path, bytes);
                Console.WriteLine(path);
            }
            return differing == 0 ? 0 : 1;
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or InvalidDataException)
        {
            Console.Error.WriteLine($"error: {e.Message}");
            return 2;
        }
    }
}
