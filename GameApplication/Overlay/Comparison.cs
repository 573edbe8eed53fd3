using GradingWorker;
using GameApplication.Grading;
using GameFramework;
using GameFramework.Imaging;
using GameHosting;
using GameHosting.Imaging;
using OpenTK.Graphics;

namespace GameApplication.Overlay;

/// <summary>What the window shows of an exercise: one of the two scenes, both side by side, or their diff.</summary>
public enum CompareView { Student, Reference, Side, Diff }

/// <summary>
/// A student's exercise and its reference in one window (<c>window &lt;exercise-id&gt; --assembly PATH</c> or
/// <c>--student</c>): each scene in its own GL context on the window, with its own texture and mesh managers,
/// both updated by the same fixed steps with the same input so they stay in sync.
/// </summary>
public sealed class Comparison(SceneInfo exercise, ExerciseImplementation student) : IDisposable
{
    public SceneInfo Exercise { get; } = exercise;
    public ExerciseImplementation Student { get; } = student;
    public CompareView View { get; set; } = CompareView.Student;

    IGraphicsContext? ReferenceContext;
    SceneDriver? Reference;
    public TextureManager StudentTextures { get; } = new();
    public TextureManager ReferenceTextures { get; } = new();
    public MeshManager StudentMeshes { get; } = new();
    public MeshManager ReferenceMeshes { get; } = new();

    /// <summary>The checker's verdict on the frame on screen, judged in the side-by-side and diff views (where both frames are read).</summary>
    public LiveVerdict Judgement { get; } = new(exercise, student.Name);

    /// <summary>The verdict's lines while both scenes are on screen (side by side, diff); null in a single scene's view.</summary>
    public IReadOnlyList<VerdictLine>? Verdict => View is CompareView.Side or CompareView.Diff ? Judgement.Lines : null;

    /// <summary>The diff view's last result: the fraction of pixels that differ beyond the checker's tolerance.</summary>
    public double? DifferingFraction { get; set; }

    /// <summary>F6: between the student's scene and the reference.</summary>
    public void Flip() => View = View == CompareView.Student ? CompareView.Reference : CompareView.Student;

    /// <summary>F7: single scene, side by side, diff, and back.</summary>
    public void NextLayout() => View = View switch
    {
        CompareView.Student or CompareView.Reference => CompareView.Side,
        CompareView.Side => CompareView.Diff,
        _ => CompareView.Student,
    };

    /// <summary>For the status line: what is on screen.</summary>
    public string Describe() => View switch
    {
        CompareView.Student => $"{Exercise.Id}: STUDENT ({Student.Name})  F6 reference, F7 side by side with the verdict",
        CompareView.Reference => $"{Exercise.Id}: REFERENCE  F6 student, F7 side by side with the verdict",
        CompareView.Side => $"{Exercise.Id}: left STUDENT, right REFERENCE  F7 diff",
        _ => string.Create(System.Globalization.CultureInfo.InvariantCulture,
            $"{Exercise.Id}: DIFF, magenta where they differ ({DifferingFraction * 100 ?? 0:0.###} % of pixels)  F7 single"),
    };

    /// <summary>The reference in a second GL context on the window, updated after every step of the student's.</summary>
    public void StartReference(MainGameWindow window, FixedStepLoop loop)
    {
        ReferenceContext ??= new GraphicsContext(MainGameWindow.Mode, window.WindowInfo);
        Activate(window, reference: true);
        var reference = new SceneDriver(Exercise.Create());
        reference.Start(window.ClientSize.Width, window.ClientSize.Height);
        Reference = reference;
        Judgement.Restarted();
        Activate(window, reference: false);
        loop.Stepped += input =>
        {
            Activate(window, reference: true);
            reference.Update(FixedStepLoop.Timestep, input);
            Activate(window, reference: false);
        };
        Console.WriteLine($"  student: {Student.Name}; F6 flips to the reference, F7 shows both side by side or their diff");
    }

    public void StopReference(MainGameWindow window)
    {
        if (Reference == null) return;
        Activate(window, reference: true);
        Reference.Stop();
        Reference = null;
        Activate(window, reference: false);
    }

    public void Resize(MainGameWindow window, int width, int height)
    {
        if (Reference == null) return;
        Activate(window, reference: true);
        Reference.Resize(width, height);
        Activate(window, reference: false);
    }

    /// <summary>Makes the student's (the window's own) or the reference's context current, with its texture and mesh managers.</summary>
    public void Activate(MainGameWindow window, bool reference)
    {
        if (reference) ReferenceContext!.MakeCurrent(window.WindowInfo);
        else window.MakeCurrent();
        TextureManager.Use(reference ? ReferenceTextures : StudentTextures);
        MeshManager.Use(reference ? ReferenceMeshes : StudentMeshes);
    }

    /// <summary>Draws what <see cref="View"/> asks for: the student's frame, the reference's, both side by side, or their diff.</summary>
    public void Render(MainGameWindow window, int w, int h, Action<SceneDriver, string> render, Action<IReadOnlyList<(RgbaImage Image, int X, int Y, float Scale)>> drawImages)
    {
        if (View != CompareView.Reference) render(window.Loop!.Driver, Exercise.Id);
        if (View == CompareView.Student) return;
        var student = View == CompareView.Reference ? null : FrameCapture.Read(w, h);
        Activate(window, reference: true);
        render(Reference!, $"{Exercise.Id} (reference)");
        var reference = View == CompareView.Reference ? null : FrameCapture.Read(w, h);
        Activate(window, reference: false);
        if (student != null && reference != null) Judgement.Judge(window.Loop!.Frame, student, reference, running: !window.Loop.Paused);
        if (View == CompareView.Side)
            drawImages([(student!, 0, h / 4, 0.5f), (reference!, w / 2, h / 4, 0.5f)]);
        else if (View == CompareView.Diff)
        {
            var diff = ImageDiff.Compare(reference!, student!);
            DifferingFraction = diff.Fraction;
            drawImages([(diff.DiffImage ?? student!, 0, 0, 1f)]);
        }
    }

    public void Dispose() => ReferenceContext?.Dispose();

    public static CompareView ParseView(string text) => text.ToLowerInvariant() switch
    {
        "student" => CompareView.Student,
        "reference" => CompareView.Reference,
        "side" => CompareView.Side,
        "diff" => CompareView.Diff,
        _ => throw new UserError($"--view '{text}' is not one of student, reference, side, diff"),
    };
}
