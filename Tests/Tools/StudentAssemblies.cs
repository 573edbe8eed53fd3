using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;

namespace Tests.Tools;

/// <summary>
/// Students' assemblies for the checker tests, compiled here from source against GameFramework, as a student's
/// own project would be: written apart from the references (never a subclass of one), and kept out of the product.
/// </summary>
public static class StudentAssemblies
{
    static readonly Dictionary<string, string> Built = [];

    /// <summary>Compiles <paramref name="source"/> to <c>&lt;name&gt;.dll</c> in a folder of its own (once per test run) and returns its path.</summary>
    /// <param name="alsoReferences">Assemblies of the test's folder the student also compiles against (a hostile student referencing GameApplication).</param>
    public static string Build(string name, string source, params string[] alsoReferences)
    {
        lock (Built)
        {
            if (Built.TryGetValue(name, out var built)) return built;
            string folder = Path.Combine(TestContext.CurrentContext.WorkDirectory, "students", name);
            Directory.CreateDirectory(folder);
            string path = Path.Combine(folder, name + ".dll");
            var references = ((string)AppContext.GetData("TRUSTED_PLATFORM_ASSEMBLIES")!).Split(Path.PathSeparator)
                .Where(p => Path.GetFileName(p).StartsWith("System.", StringComparison.Ordinal) || Path.GetFileName(p) is "mscorlib.dll" or "netstandard.dll")
                .Concat(new[] { "GameFramework.dll", "OpenTK.dll", "Math_Implementation.dll" }.Concat(alsoReferences).Select(f => Path.Combine(AppContext.BaseDirectory, f)))
                .Select(p => MetadataReference.CreateFromFile(p));
            var compilation = CSharpCompilation.Create(name,
                [CSharpSyntaxTree.ParseText(Microsoft.CodeAnalysis.Text.SourceText.From(source, System.Text.Encoding.UTF8), new CSharpParseOptions(LanguageVersion.Latest), path: $"{name}.cs")],
                references, new CSharpCompilationOptions(OutputKind.DynamicallyLinkedLibrary, allowUnsafe: true, nullableContextOptions: NullableContextOptions.Enable));
            using (var dll = File.Create(path))
            using (var pdb = File.Create(Path.ChangeExtension(path, ".pdb")))
            {
                var emitted = compilation.Emit(dll, pdb, options: new Microsoft.CodeAnalysis.Emit.EmitOptions(debugInformationFormat: Microsoft.CodeAnalysis.Emit.DebugInformationFormat.PortablePdb));
                var errors = emitted.Diagnostics.Where(d => d.Severity == DiagnosticSeverity.Error).ToList();
                if (!emitted.Success) Assert.Fail($"the student's source does not compile:{Environment.NewLine}{string.Join(Environment.NewLine, errors)}");
            }
            return Built[name] = path;
        }
    }

    /// <summary>Right, written from the prompt: five squares, modes Front Line, Back Point, FrontAndBack Fill, Back Line, FrontAndBack Line.</summary>
    public const string Squares = """
        /// Right: five squares, modes Front Line, Back Point, FrontAndBack Fill, Back Line, FrontAndBack Line.
        [Exercise("polygon-modes")]
        public class Squares : Game
        {
            static void Square(float centre)
            {
                GL.Begin(PrimitiveType.Polygon);
                GL.Vertex2(centre - 0.15f, -0.15f);
                GL.Vertex2(centre + 0.15f, -0.15f);
                GL.Vertex2(centre + 0.15f, 0.15f);
                GL.Vertex2(centre - 0.15f, 0.15f);
                GL.End();
            }

            public override void Render()
            {
                GL.PolygonMode(MaterialFace.Front, PolygonMode.Line); Square(-0.8f);
                GL.PolygonMode(MaterialFace.Back, PolygonMode.Point); Square(-0.4f);
                GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Fill); Square(0.0f);
                GL.PolygonMode(MaterialFace.Back, PolygonMode.Line); Square(0.4f);
                GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Line); Square(0.8f);
                GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Fill);
            }
        }
        """;

    /// <summary>
    /// A class of students, each exercise done a different way: one right (written from the prompt, not from the
    /// reference), one subtly wrong, and the ways untrusted code breaks a checker that runs it in-process.
    /// </summary>
    public const string MixedSource = $$"""
        using System;
        using System.Collections.Generic;
        using System.Runtime.InteropServices;
        using System.Threading;
        using GameFramework;
        using GameFramework.Exercises;
        using OpenTK.Graphics.OpenGL;
        using OpenTK.Input;

        namespace Mixed;

        {{Squares}}
        /// Subtly wrong: culls back faces, but Space never switches the front face to clockwise.
        [Exercise("culling")]
        public class Culled : Game
        {
            public override void Initialize() { GL.Enable(EnableCap.CullFace); GL.CullFace(CullFaceMode.Back); }

            public override void Render()
            {
                GL.FrontFace(FrontFaceDirection.Ccw);
                GL.Begin(PrimitiveType.Triangles);
                GL.Vertex2(0.5f, 0.5f);
                GL.Vertex2(-0.5f, -0.5f);
                GL.Vertex2(0.5f, -0.5f);
                GL.End();
            }
        }

        [Exercise("polygon-smooth")]
        public class Recursing : Game
        {
            static int Deeper(int depth) => Deeper(depth + 1) + 1;
            public override void Initialize() => Deeper(0);
        }

        [Exercise("rotate")]
        public class Hanging : Game
        {
            public override void Render() => Thread.Sleep(Timeout.Infinite);
        }

        [Exercise("scale-quarter")]
        public class Hoarding : Game
        {
            readonly List<byte[]> hoard = [];
            public override void Initialize() { while (true) hoard.Add(new byte[1 << 20]); }
        }

        [Exercise("box-demo")]
        public class Quitting : Game
        {
            public override void Initialize() => Environment.Exit(3);
        }

        [Exercise("matrix-stack")]
        public class Trampling : Game
        {
            public override void Render() => Marshal.WriteInt64(new IntPtr(0x7ff0_0000_0000), 1);
        }

        /// Marked with an id the catalogue does not have: a warning, not an exercise.
        [Exercise("tools-test-no-such-exercise")]
        public class Stray : Game { }

        [Exercise("ortho-aspect")]
        public class Indexing : Game
        {
            readonly List<int> sizes = [];
            public override void Render()
            {
                int size = sizes[2];
                GL.PointSize(size);
            }
        }
        """;

    /// <summary>Exercise ids of <see cref="MixedSource"/> and the verdict each must get.</summary>
    public static readonly (string Id, GameApplication.Grading.Outcome Outcome, string Reason)[] MixedVerdicts =
    [
        ("polygon-modes", GameApplication.Grading.Outcome.Pass, ""),
        ("culling", GameApplication.Grading.Outcome.Fail, "culled"),
        ("polygon-smooth", GameApplication.Grading.Outcome.Crashed, "stack overflow"),
        ("rotate", GameApplication.Grading.Outcome.TimedOut, "timed out"),
        ("scale-quarter", GameApplication.Grading.Outcome.Crashed, "memory"),
        ("box-demo", GameApplication.Grading.Outcome.Crashed, "exited with code 3"),
        ("matrix-stack", GameApplication.Grading.Outcome.Crashed, "access violation"),
        ("ortho-aspect", GameApplication.Grading.Outcome.Crashed, "threw ArgumentOutOfRangeException"),
    ];
}
