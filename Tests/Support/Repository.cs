namespace Tests.Support;

public static class Repository
{
    /// <summary>The repository root: the folder above the test binary that holds OpenGL1X.sln.</summary>
    public static string Root()
    {
        for (var dir = new DirectoryInfo(AppContext.BaseDirectory); dir != null; dir = dir.Parent)
            if (File.Exists(Path.Combine(dir.FullName, "OpenGL1X.sln"))) return dir.FullName;
        throw new InvalidOperationException($"no OpenGL1X.sln above {AppContext.BaseDirectory}");
    }
}
