using GameApplication.Grading;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;

namespace Tests.Tools;

/// <summary>
/// The fingerprint that tells an untouched starter: the same for the starters compiled unoptimised and optimised
/// (Debug and Release), different as soon as a student changes one line of one, whatever the line does.
/// </summary>
public class StarterFingerprintTests
{
    static string StartersFolder()
    {
        for (var dir = new DirectoryInfo(AppContext.BaseDirectory); dir != null; dir = dir.Parent)
            if (File.Exists(Path.Combine(dir.FullName, "OpenGL1X.sln"))) return Path.Combine(dir.FullName, "Exercises");
        throw new InvalidOperationException("no OpenGL1X.sln above the test binary");
    }

    /// <summary>Compiles the starters (one file replaced by <paramref name="replace"/>) into an assembly of their own and returns its fingerprints.</summary>
    static IReadOnlyDictionary<string, string> Compile(string name, OptimizationLevel optimization, (string File, string Source)? replace = null)
    {
        var trees = Directory.EnumerateFiles(StartersFolder(), "*.cs").Order(StringComparer.Ordinal).Select(file =>
        {
            string source = replace is { } r && Path.GetFileName(file) == r.File ? r.Source : File.ReadAllText(file);
            return CSharpSyntaxTree.ParseText(source, new CSharpParseOptions(LanguageVersion.Latest), path: file);
        });
        string[] implicitUsings = ["System", "System.Collections.Generic", "System.IO", "System.Linq", "System.Threading", "System.Threading.Tasks"];
        var usings = CSharpSyntaxTree.ParseText(string.Concat(implicitUsings.Select(u => $"global using global::{u};\n")), new CSharpParseOptions(LanguageVersion.Latest));
        var references = ((string)AppContext.GetData("TRUSTED_PLATFORM_ASSEMBLIES")!).Split(Path.PathSeparator)
            .Where(p => Path.GetFileName(p).StartsWith("System.", StringComparison.Ordinal) || Path.GetFileName(p) is "mscorlib.dll" or "netstandard.dll")
            .Concat(new[] { "GameFramework.dll", "OpenTK.dll", "Math_Implementation.dll" }.Select(f => Path.Combine(AppContext.BaseDirectory, f)))
            .Select(p => MetadataReference.CreateFromFile(p));
        var compilation = CSharpCompilation.Create(name, trees.Append(usings), references,
            new CSharpCompilationOptions(OutputKind.DynamicallyLinkedLibrary, optimizationLevel: optimization, nullableContextOptions: NullableContextOptions.Enable));
        string folder = Path.Combine(TestContext.CurrentContext.WorkDirectory, "fingerprints", name);
        Directory.CreateDirectory(folder);
        string path = Path.Combine(folder, "MyExercises.dll");
        using (var dll = File.Create(path))
        {
            var emitted = compilation.Emit(dll);
            Assert.That(emitted.Success, Is.True, string.Join(Environment.NewLine, emitted.Diagnostics.Where(d => d.Severity == DiagnosticSeverity.Error)));
        }
        return StarterFingerprint.Of(path);
    }

    [TestCase(OptimizationLevel.Debug)]
    [TestCase(OptimizationLevel.Release)]
    public void EveryStarterCompiledEitherWayHasItsCommittedFingerprint(OptimizationLevel optimization)
    {
        var fingerprints = Compile($"starters-{optimization}", optimization);
        Assert.That(fingerprints, Is.EquivalentTo(StarterFingerprint.Starters));
    }

    /// <summary>One line of the box-demo starter changed the ways a student might, each alone.</summary>
    [TestCase("LookAt(0.5f, 0.5f, 0.5f,", "LookAt(0.5f, 0.6f, 0.5f,", TestName = "a number")]
    [TestCase("        grid.Render();", "        grid.Render();\n        GL.Color3(1.0f, 0.0f, 0.0f);", TestName = "a call added")]
    [TestCase("        grid.Render();", "        // grid.Render();", TestName = "a call taken out")]
    [TestCase("public class BoxDemoExercise : MatrixScene", "public class BoxDemoExercise : GridScaffold", TestName = "another base class")]
    [TestCase("    Grid grid = null!;", "    Grid grid = null!;\n    float angle;", TestName = "a field added")]
    public void OneChangedLineIsNoLongerTheStarter(string line, string changed)
    {
        string source = File.ReadAllText(Path.Combine(StartersFolder(), "BoxDemo.cs"));
        Assert.That(source, Does.Contain(line), "the starter has the line the test changes");
        foreach (var optimization in new[] { OptimizationLevel.Debug, OptimizationLevel.Release })
        {
            var fingerprints = Compile($"box-demo-{TestContext.CurrentContext.Test.Name}-{optimization}", optimization, ("BoxDemo.cs", source.Replace(line, changed, StringComparison.Ordinal)));
            Assert.That(fingerprints["box-demo"], Is.Not.EqualTo(StarterFingerprint.Starters["box-demo"]), $"{optimization}: the changed starter");
            Assert.That(fingerprints["matrix-stack"], Is.EqualTo(StarterFingerprint.Starters["matrix-stack"]), $"{optimization}: the starters left alone");
        }
    }
}
