namespace GameFramework;

/// <summary>
/// The assets more than one chapter loads, by their path under the program's folder (the build copies
/// <c>Assets/</c> next to it). 1.10 introduces the test object (the project's stand-in for the book's monkey) and
/// 1.11 keeps using it, so its path lives here rather than in a 1.10 scene class.
/// </summary>
public static class AssetPaths
{
    /// <summary>1.10.3.2's OBJ test object, relative to the program's folder.</summary>
    public const string TestObject = "Assets/Meshes/test_object.obj";

    /// <summary>The full path of an asset under the program's folder.</summary>
    public static string Full(string relative) => Path.Combine(AppContext.BaseDirectory, relative);
}
