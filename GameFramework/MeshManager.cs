namespace GameFramework;

/// <summary>
/// Book 1.10.4.3 "On Your Own": reference-counted OBJ meshes on the pattern of the
/// <see cref="TextureManager"/>. <see cref="LoadModel"/> hands out a handle (the index of the mesh's
/// slot); loading the same file again returns the same handle and adds a reference;
/// <see cref="UnloadModel"/> drops one and destroys the <see cref="OBJModel"/> (its vertex buffer) at
/// zero, freeing the slot. <see cref="Shutdown"/> warns about every mesh still referenced — a leak —
/// and destroys it.
/// </summary>
/// <remarks>The book's sample calls this class <c>ModelManager</c> and the mesh <c>OBJLoader</c>; the
/// companion keeps one name per concept: <c>MeshManager</c> and <c>OBJModel</c>.</remarks>
public sealed class MeshManager
{
    // One per thread, as a GL context is current on one thread only and the handles it gives out belong to that
    // context: the grader renders a student's scene and the reference on threads of their own.
    [ThreadStatic] static MeshManager? instance;

    /// <summary>The shared manager the scenes use (the book's singleton), one for each thread's GL context.</summary>
    public static MeshManager Instance { get => instance ??= new(); private set => instance = value; }

    /// <summary>
    /// Makes <paramref name="manager"/> the one <see cref="Instance"/> returns and gives back the previous one: for a
    /// host that runs two scenes at once, each in its own GL context (a student's exercise beside the reference).
    /// </summary>
    public static MeshManager Use(MeshManager manager)
    {
        var previous = Instance;
        Instance = manager;
        return previous;
    }

    sealed class MeshInstance
    {
        public required OBJModel Model;
        public required string Path;
        public int RefCount;
    }

    readonly List<MeshInstance?> managedMeshes = [];
    bool isInitialized;

    /// <summary>Where warnings go (meshes still referenced at shutdown).</summary>
    public TextWriter Warnings { get; set; }

    /// <param name="warnings">Where warnings go; <see cref="Console.Error"/> when null.</param>
    public MeshManager(TextWriter? warnings = null)
    {
        Warnings = warnings ?? Console.Error;
    }

    public bool IsInitialized => isInitialized;

    /// <summary>How many distinct meshes are loaded now.</summary>
    public int LoadedCount => managedMeshes.Count(m => m != null);

    /// <summary>Starts the manager; needs a current GL context for the loads that follow.</summary>
    public void Initialize()
    {
        if (isInitialized)
        {
            // A previous scene never shut down (it threw in Initialize); its context is gone with its buffers.
            Warning($"mesh manager initialized twice; forgetting {LoadedCount} mesh(es) of the previous session");
            managedMeshes.Clear();
        }
        isInitialized = true;
    }

    /// <summary>Destroys every mesh, warning about each one still referenced, and stops the manager.</summary>
    public void Shutdown()
    {
        InitCheck(nameof(Shutdown));
        foreach (var mesh in managedMeshes)
        {
            if (mesh == null) continue;
            Warning($"mesh still referenced {mesh.RefCount} time(s) at shutdown: {mesh.Path}");
            mesh.Model.Destroy();
        }
        managedMeshes.Clear();
        isInitialized = false;
    }

    /// <summary>Loads an OBJ file into a vertex buffer (or returns the handle it already has, adding a reference).</summary>
    /// <param name="path">Relative to the application folder (e.g. <c>Assets/Meshes/test_object.obj</c>) or absolute.</param>
    /// <returns>The mesh's handle for <see cref="GetModel"/> and <see cref="UnloadModel"/>.</returns>
    /// <exception cref="InvalidDataException">The file is missing or not valid OBJ; the message names file and line.</exception>
    public int LoadModel(string path) => LoadModel(path, null);

    /// <summary>As <see cref="LoadModel(string)"/>, with the file already read (by a caller that reported its errors first): it is not read again.</summary>
    public int LoadModel(string path, ObjMesh? alreadyRead)
    {
        InitCheck(nameof(LoadModel));
        if (string.IsNullOrEmpty(path)) throw new ArgumentException("mesh path is null or empty", nameof(path));
        string fullPath = ResolvePath(path);

        for (int i = 0; i < managedMeshes.Count; i++)
        {
            if (managedMeshes[i] is { } loaded && loaded.Path == fullPath)
            {
                loaded.RefCount += 1;
                return i;
            }
        }

        var mesh = new MeshInstance { Model = alreadyRead != null ? new OBJModel(alreadyRead) : new OBJModel(fullPath), Path = fullPath, RefCount = 1 };
        int free = managedMeshes.IndexOf(null);
        if (free >= 0)
        {
            managedMeshes[free] = mesh;
            return free;
        }
        managedMeshes.Add(mesh);
        return managedMeshes.Count - 1;
    }

    /// <summary>Drops one reference; at zero the mesh's buffer is deleted and the handle becomes invalid.</summary>
    public void UnloadModel(int handle)
    {
        var mesh = Get(handle, nameof(UnloadModel));
        mesh.RefCount -= 1;
        if (mesh.RefCount > 0) return;
        mesh.Model.Destroy();
        managedMeshes[handle] = null;
    }

    /// <summary>The loaded model, to <c>Render</c>.</summary>
    public OBJModel GetModel(int handle) => Get(handle, nameof(GetModel)).Model;

    /// <summary>How many references the handle holds now.</summary>
    public int GetReferenceCount(int handle) => Get(handle, nameof(GetReferenceCount)).RefCount;

    /// <summary>A relative path is taken from the application's folder, where the build copies <c>Assets/</c>.</summary>
    public static string ResolvePath(string path) =>
        Path.GetFullPath(Path.IsPathRooted(path) ? path : Path.Combine(AppContext.BaseDirectory, path));

    MeshInstance Get(int handle, string function)
    {
        InitCheck(function);
        if (handle < 0 || handle >= managedMeshes.Count)
            throw new ArgumentOutOfRangeException(nameof(handle), handle,
                $"{function}: no mesh handle {handle} (handles 0..{managedMeshes.Count - 1} exist)");
        return managedMeshes[handle]
            ?? throw new ArgumentException($"{function}: mesh handle {handle} was unloaded", nameof(handle));
    }

    void InitCheck(string function)
    {
        if (!isInitialized) throw new InvalidOperationException($"MeshManager.{function} called before Initialize");
    }

    void Warning(string message) => Warnings.WriteLine($"warning: {message}");
}
