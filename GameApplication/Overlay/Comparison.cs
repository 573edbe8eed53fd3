using GradingWorker;
using GameApplication.Grading;
using GameFramework;
using GameHosting;
using OpenTK.Graphics;

namespace GameApplication.Overlay;

/// <summary>What the window shows of an exercise: one of the two scenes, both side by side, or their diff.</summary>
public enum CompareView { Student, Reference, Side, Diff }

/// <summary>
/// A student's exercise and its reference in one window (<c>window &lt;exercise-id&gt; --assembly PATH</c> or
/// <c>--student</c>): each scene in its own GL context on the window, with its own texture and mesh managers,
/// both updated by the same fixed steps with the same input so they stay in sync.
/// </summary>
public sealed class Comparison(SceneInfo exercise, ExerciseImplementation student)
{
    public SceneInfo Exercise { get; } = exercise;
    public ExerciseImplementation Student { get; } = student;
    public CompareView View { get; set; } = CompareView.Student;

    public IGraphicsContext? ReferenceContext { get; set; }
    public SceneDriver? Reference { get; set; }
    public TextureManager StudentTextures { get; } = new();
    public TextureManager ReferenceTextures { get; } = new();
    public MeshManager StudentMeshes { get; } = new();
    public MeshManager ReferenceMeshes { get; } = new();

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
        CompareView.Student => $"{Exercise.Id}: STUDENT ({Student.Name})  F6 reference, F7 side by side",
        CompareView.Reference => $"{Exercise.Id}: REFERENCE  F6 student, F7 side by side",
        CompareView.Side => $"{Exercise.Id}: left STUDENT, right REFERENCE  F7 diff",
        _ => string.Create(System.Globalization.CultureInfo.InvariantCulture,
            $"{Exercise.Id}: DIFF, magenta where they differ ({DifferingFraction * 100 ?? 0:0.###} % of pixels)  F7 single"),
    };

    public static CompareView ParseView(string text) => text.ToLowerInvariant() switch
    {
        "student" => CompareView.Student,
        "reference" => CompareView.Reference,
        "side" => CompareView.Side,
        "diff" => CompareView.Diff,
        _ => throw new UserError($"--view '{text}' is not one of student, reference, side, diff"),
    };
}
