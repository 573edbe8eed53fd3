using GameFramework;
using GameFramework.Exercises;
using System.Reflection;
using System.Reflection.Metadata;
using System.Reflection.PortableExecutable;
using System.Runtime.Loader;

namespace GradingWorker;

/// <summary>What is wrong with a submission (missing, not an assembly, one of ours, too large): the grader's usage error.</summary>
public sealed class SubmissionError(string message) : Exception(message);

/// <summary>A student's implementation of one exercise: a way to make it, or why there is none.</summary>
/// <param name="ProblemKind">What <paramref name="Problem"/> counts as (<see cref="FailureKinds"/>): not submitted when no class
/// is marked, a failure when the marked class cannot be used (several, not a Game, no constructor).</param>
public sealed record ExerciseImplementation(string Id, string Name, Func<Game>? Create, string? Problem, string ProblemKind = FailureKinds.Fail);

/// <summary>
/// Finds the <see cref="ExerciseAttribute"/>-marked <see cref="Game"/> classes of a student's assembly built against
/// GameFramework: the repository's student project (Exercises/, the starters) or a student's own build of it.
/// </summary>
public sealed class ExerciseDiscovery
{
    readonly Dictionary<string, List<Type>> byId;

    public Assembly Assembly { get; }

    /// <summary>Every id some class of the assembly is marked with.</summary>
    public IReadOnlyCollection<string> Ids => byId.Keys;

    public ExerciseDiscovery(Assembly assembly)
    {
        Assembly = assembly;
        Type[] types;
        try { types = assembly.GetTypes(); }
        catch (ReflectionTypeLoadException e)
        {
            string cause = e.LoaderExceptions.FirstOrDefault(x => x != null)?.Message ?? e.Message;
            throw new SubmissionError($"{assembly.Location}: cannot load its classes ({cause})");
        }
        byId = types
            .Select(t => (Type: t, Attribute: t.GetCustomAttribute<ExerciseAttribute>()))
            .Where(x => x.Attribute != null)
            .GroupBy(x => x.Attribute!.Id, x => x.Type)
            .ToDictionary(g => g.Key, g => g.OrderBy(t => t.FullName, StringComparer.Ordinal).ToList());
    }

    /// <summary>The implementation of <paramref name="id"/>, or the reason it cannot be run.</summary>
    public ExerciseImplementation Find(string id)
    {
        string where = Assembly.GetName().Name ?? Assembly.Location;
        if (!byId.TryGetValue(id, out var types))
            return new(id, where, null, $"no class in {where} is marked [Exercise(\"{id}\")]", FailureKinds.NotSubmitted);
        if (types.Count > 1)
            return new(id, where, null, $"several classes in {where} are marked [Exercise(\"{id}\")]: {string.Join(", ", types.Select(t => t.FullName))}");
        var type = types[0];
        string name = type.FullName ?? type.Name;
        if (!typeof(Game).IsAssignableFrom(type))
            return new(id, name, null, type.IsSubclassOfGameNamed()
                ? $"{name} derives from a GameFramework.Game of another copy of GameFramework.dll than the one running the check"
                : $"{name} is marked [Exercise(\"{id}\")] but is not a GameFramework.Game subclass");
        if (type.IsAbstract || type.ContainsGenericParameters)
            return new(id, name, null, $"{name} is abstract or generic: the checker cannot create it");
        var constructor = type.GetConstructor(Type.EmptyTypes);
        if (constructor == null)
            return new(id, name, null, $"{name} has no public parameterless constructor");
        return new(id, name, () => (Game)constructor.Invoke(null), null);
    }

    /// <summary>Assemblies of the companion and its libraries: a student's assembly must have a name of its own.</summary>
    static readonly string[] OurAssemblies = ["GameApplication", "GameFramework", "GameHosting", "GradingWorker", "Math_Implementation", "OpenTK", "StbImageSharp", "StbImageWriteSharp", "System.CommandLine"];

    /// <summary>The assemblies that hold the reference scenes: never loaded where a student's code runs.</summary>
    public static readonly string[] ReferenceAssemblies = ["GameApplication"];

    /// <summary>The largest student assembly the checker reads (a course's exercises are well under 1 MB).</summary>
    public const long MaxAssemblyBytes = 64L * 1024 * 1024;

    /// <summary>
    /// A regular file of at most <see cref="MaxAssemblyBytes"/>, checked without opening it (a FIFO would block the
    /// open, a device or a sparse file of gigabytes would be read for ever).
    /// </summary>
    /// <exception cref="SubmissionError">Missing, not a regular file, or too large.</exception>
    public static void CheckFile(string path)
    {
        var file = new FileInfo(Path.GetFullPath(path));
        if (file.LinkTarget != null && file.ResolveLinkTarget(returnFinalTarget: true) is FileInfo target) file = target;
        if (!file.Exists) throw new SubmissionError($"{path}: no such file (--assembly wants the student's built .dll)");
        if (!IsRegularFile(file.FullName)) throw new SubmissionError($"{path}: not a regular file with an assembly in it (empty, a pipe, a device or a socket)");
        if (file.Length > MaxAssemblyBytes)
            throw new SubmissionError($"{path}: {file.Length / (1024 * 1024)} MB is larger than {MaxAssemblyBytes / (1024 * 1024)} MB, the limit for a student's assembly");
    }

    /// <summary>
    /// .NET shows no file type, but a FIFO, a socket or a device has no size (stat's st_size is 0) and an empty
    /// regular file holds no assembly either: a file with bytes in it is a regular file (links are resolved above).
    /// </summary>
    static bool IsRegularFile(string path) => new FileInfo(path).Length > 0;

    /// <summary>
    /// What the checker can tell about a student's assembly without running any of its code: the file exists, is a
    /// .NET assembly (its metadata only is read), and is not one of the companion's own.
    /// </summary>
    /// <exception cref="SubmissionError">The file is missing, not a .NET assembly, or one of ours; the message names it.</exception>
    public static AssemblyName CheckStudentAssembly(string path)
    {
        string full = Path.GetFullPath(path);
        CheckFile(path);
        AssemblyName name;
        try { name = AssemblyName.GetAssemblyName(full); }
        catch (Exception e) when (e is BadImageFormatException or FileLoadException or IOException)
        {
            throw new SubmissionError($"{path}: not a .NET assembly ({e.Message})");
        }
        if (OurAssemblies.Contains(name.Name, StringComparer.OrdinalIgnoreCase))
            throw new SubmissionError(name.Name == "GameApplication"
                ? $"{path}: is GameApplication, the checker itself; --assembly wants the build of a student's project, e.g. Exercises/bin/Debug/net10.0/MyExercises.dll"
                : $"{path}: is {name.Name}, part of the companion; a student's assembly needs a name of its own");
        return name;
    }

    static readonly HashSet<string> ResolveFolders = [];

    /// <summary>
    /// Loads a student's assembly into the default load context, so that its references to GameFramework
    /// (and OpenTK) bind to the copies already running and its Game subclasses are our Game.
    /// </summary>
    /// <exception cref="SubmissionError">The file is missing, is not a .NET assembly or is one of ours; the message names it.</exception>
    public static Assembly LoadAssembly(string path)
    {
        string full = Path.GetFullPath(path);
        var name = CheckStudentAssembly(path);
        var loaded = AssemblyLoadContext.Default.Assemblies.FirstOrDefault(a => a.GetName().Name == name.Name);
        if (loaded != null)
        {
            // The same file, or a copy of the same build (the starters beside the application and beside a test).
            if (string.Equals(Path.GetFullPath(loaded.Location), full, StringComparison.Ordinal) || SameBuild(loaded, full)) return loaded;
            throw new SubmissionError($"{path}: an assembly named {name.Name} is already loaded from {loaded.Location}; give the student's project another name");
        }

        lock (ResolveFolders)
        {
            // The student's own dependencies (other than GameFramework, OpenTK, ... which the default
            // context already has) are looked up next to the student's assembly.
            if (ResolveFolders.Count == 0) AssemblyLoadContext.Default.Resolving += ResolveNextToStudent;
            ResolveFolders.Add(Path.GetDirectoryName(full)!);
        }
        try { return AssemblyLoadContext.Default.LoadFromAssemblyPath(full); }
        catch (Exception e) when (e is BadImageFormatException or FileLoadException)
        {
            throw new SubmissionError($"{path}: cannot load the assembly ({e.Message})");
        }
    }

    /// <summary>Whether the file at <paramref name="path"/> is the build <paramref name="loaded"/> came from (the same module version id).</summary>
    static bool SameBuild(Assembly loaded, string path)
    {
        try
        {
            using var stream = File.OpenRead(path);
            using var pe = new PEReader(stream);
            var metadata = pe.GetMetadataReader();
            return metadata.GetGuid(metadata.GetModuleDefinition().Mvid) == loaded.ManifestModule.ModuleVersionId;
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or BadImageFormatException or InvalidOperationException)
        {
            return false;
        }
    }

    static Assembly? ResolveNextToStudent(AssemblyLoadContext context, AssemblyName name)
    {
        string[] folders;
        lock (ResolveFolders) folders = [.. ResolveFolders];
        // The reference scenes stay out, though a student hands in a build folder that holds a copy of them.
        if (ReferenceAssemblies.Contains(name.Name, StringComparer.OrdinalIgnoreCase)) return null;
        foreach (var folder in folders)
        {
            string candidate = Path.Combine(folder, name.Name + ".dll");
            if (File.Exists(candidate)) return context.LoadFromAssemblyPath(candidate);
        }
        return null;
    }
}

static class TypeNames
{
    /// <summary>True when some base class is called GameFramework.Game (from another load of the assembly).</summary>
    public static bool IsSubclassOfGameNamed(this Type type)
    {
        for (var t = type.BaseType; t != null; t = t.BaseType)
            if (t.FullName == typeof(Game).FullName) return true;
        return false;
    }
}
