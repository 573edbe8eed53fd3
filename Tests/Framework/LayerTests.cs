using System.Reflection;
using System.Xml.Linq;
using GameApplication.Cli;
using GameFramework;
using GameHosting;

namespace Tests.Framework;

/// <summary>
/// Which project is which (docs/conventions.md, "Layers"): GameFramework is the student's library and holds nothing
/// of the hosts, the CLI or the grader; GameHosting runs scenes; the student project Exercises/ builds against
/// GameFramework alone, so every type a starter needs is in the student's library and no reference solution is
/// within its reach.
/// </summary>
public class LayerTests
{
    static readonly Assembly Framework = typeof(Game).Assembly;

    static IEnumerable<string> References(Assembly assembly) => assembly.GetReferencedAssemblies().Select(a => a.Name!);

    [Test]
    public void GameFrameworkReferencesNothingOfTheHostsTheCliOrTheGrader()
    {
        Assert.Multiple(() =>
        {
            Assert.That(References(Framework), Has.None.AnyOf("GameHosting", "GameApplication", "System.CommandLine", "StbImageWriteSharp"));
            Assert.That(References(Framework).Where(r => !r.StartsWith("System.", StringComparison.Ordinal)),
                Is.SubsetOf(new[] { "Math_Implementation", "OpenTK", "StbImageSharp", "netstandard", "mscorlib" }), "the student's library's dependencies");
            // OSMesa, the native map and the window's P/Invoke are the hosts': a student's library calls no native code of its own.
            var nativeCalls = Framework.GetTypes().SelectMany(t => t.GetMethods(BindingFlags.DeclaredOnly | BindingFlags.Static | BindingFlags.Public | BindingFlags.NonPublic))
                .Where(m => m.Attributes.HasFlag(MethodAttributes.PinvokeImpl)).Select(m => $"{m.DeclaringType!.FullName}.{m.Name}");
            Assert.That(nativeCalls, Is.Empty, "native calls in GameFramework");
            foreach (var host in new[] { "Hosting", "Native", "Grading" })
                Assert.That(Framework.GetTypes().Select(t => t.Namespace ?? ""), Has.None.Contain(host), $"a {host} namespace in GameFramework");
            Assert.That(Framework.GetTypes().Where(t => typeof(Game).IsAssignableFrom(t) && !t.IsAbstract).Select(t => t.Name),
                Is.SubsetOf(new[] { "LightingScene", "MaterialTestScene" }), "the only whole scenes in the student's library are the book's test scenes the exercises start from");
        });
    }

    [Test]
    public void TheHostsAndTheCatalogueAreOutsideTheStudentsLibrary()
    {
        Assert.Multiple(() =>
        {
            foreach (var host in new[] { typeof(OffscreenHost), typeof(OffscreenContext), typeof(SceneDriver), typeof(FixedStepLoop), typeof(FrameCapture),
                typeof(GLCheck), typeof(InputScript), typeof(GameHosting.Imaging.ImageDiff), typeof(GameHosting.Imaging.PngWriter), typeof(GameHosting.Native.OpenTKNative) })
                Assert.That(host.Assembly.GetName().Name, Is.EqualTo("GameHosting"), host.Name);
            Assert.That(typeof(GameApplication.SceneInfo).Assembly.GetName().Name, Is.EqualTo("GameApplication"));
            Assert.That(References(typeof(OffscreenHost).Assembly), Has.None.AnyOf("GameApplication", "System.CommandLine"), "GameHosting runs scenes; it knows no CLI");
        });
    }

    [Test]
    public void TheStarterProjectNeedsOnlyTheStudentsLibrary()
    {
        // Every type a starter uses comes from an assembly it references; those are the student's library, OpenTK and the runtime.
        var starters = CheckCommand.StarterAssembly;
        var allowed = new[] { "GameFramework", "Math_Implementation", "OpenTK" };
        Assert.Multiple(() =>
        {
            Assert.That(References(starters).Where(r => !r.StartsWith("System.", StringComparison.Ordinal) && r is not ("netstandard" or "mscorlib")), Is.SubsetOf(allowed));
            var usedFrom = starters.GetTypes().SelectMany(t => new[] { t.BaseType! }.Concat(t.GetFields(BindingFlags.Instance | BindingFlags.NonPublic | BindingFlags.Public).Select(f => f.FieldType)))
                .Select(t => t.Assembly.GetName().Name!).Distinct();
            Assert.That(usedFrom.Where(a => !a.StartsWith("System.", StringComparison.Ordinal)), Is.SubsetOf(allowed.Append("MyExercises")),
                "the starters' base classes and fields come from the student's library");
            Assert.That(starters.GetTypes().Select(t => t.BaseType!.Name), Does.Contain(nameof(GridScaffold)).And.Contain(nameof(MatrixScene)).And.Contain(nameof(LightingScene)).And.Contain(nameof(MaterialTestScene)),
                "the scaffolds the book gives are in GameFramework");

            var project = XDocument.Load(Path.Combine(RepositoryRoot(), "Exercises", "Exercises.csproj"));
            var projectReferences = project.Descendants("ProjectReference").Select(r => Path.GetFileNameWithoutExtension(r.Attribute("Include")!.Value.Replace('\\', '/')));
            Assert.That(projectReferences, Is.EquivalentTo(new[] { "GameFramework", "Math_Implementation" }), "Exercises.csproj references the student's library only");
        });
    }

    static string RepositoryRoot()
    {
        for (var dir = new DirectoryInfo(AppContext.BaseDirectory); dir != null; dir = dir.Parent)
            if (File.Exists(Path.Combine(dir.FullName, "OpenGL1X.sln"))) return dir.FullName;
        throw new InvalidOperationException("no OpenGL1X.sln above the test binary");
    }
}
