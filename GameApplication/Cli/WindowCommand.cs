using System.CommandLine;
using GameFramework;
using GameFramework.Imaging;
using GameHosting.Imaging;

namespace GameApplication.Cli;

/// <summary>
/// `window [id]`: the chapter browser window, where a student steps through the book (the program's default); on an
/// exercise, with --assembly or --student, the student's scene against the reference.
/// </summary>
public static class WindowCommand
{
    public static Command Build()
    {
        var id = new Argument<string?>("id") { Description = "Scene to open (default: the first).", Arity = ArgumentArity.ZeroOrOne };
        var frames = OptionValues.OptionalInt("--frames", "Run this many fixed 1/60 s frames, save the last with --screenshot, and exit (0: the render before any update)", 0, OptionValues.MaxFrame);
        var screenshot = new Option<string?>("--screenshot") { Description = "PNG file for the last frame (with --frames)." };
        var assembly = new Option<string?>("--assembly") { Description = "An exercise: the student's .dll with its [Exercise(\"<id>\")] class, shown against the reference (F6 flips, F7 side by side / diff)." };
        var student = new Option<bool>("--student") { Description = "An exercise: the in-tree starter of GameApplication/Exercises against the reference." };
        var view = new Option<string>("--view") { Description = "With --frames on an exercise: student, reference, side or diff.", DefaultValueFactory = _ => "student" };
        var command = new Command("window", "Open the window on a scene, or on an exercise with the student's scene against the reference.")
            { id, frames, screenshot, assembly, student, view };
        command.SetAction(r => Run(r.GetValue(id), r.GetValue(frames), r.GetValue(screenshot), r.GetValue(assembly), r.GetValue(student),
            Overlay.Comparison.ParseView(r.GetValue(view)!), r.InvocationConfiguration.Output));
        return command;
    }

    /// <summary>The window on the first scene until it is closed: what the program does without arguments.</summary>
    public static int RunFirstScene(TextWriter stdout) => RunUntilClosed(MainGameWindow.Open(SceneCatalog.All[0]), stdout);

    /// <exception cref="UserError">An unknown id, --assembly or --student on a demo, --frames without --screenshot or the other way round.</exception>
    static int Run(string? id, int? frames, string? screenshot, string? assemblyPath, bool student, Overlay.CompareView view, TextWriter stdout)
    {
        var scene = id == null ? SceneCatalog.All[0] : SceneCatalog.Find(id);
        bool compare = assemblyPath != null || student;
        if (compare && !scene.IsExercise) throw new UserError($"'{scene.Id}' is a demo, not an exercise: --assembly and --student compare an exercise with its reference");
        if (screenshot != null) OptionValues.CheckOutput("--screenshot", screenshot, isFolder: false);
        if (frames == null && screenshot != null) throw new UserError("--screenshot needs --frames N (the frame to save)");
        if (frames != null && screenshot == null) throw new UserError("--frames needs --screenshot FILE");
        MainGameWindow Open()
        {
            if (!compare) return MainGameWindow.Open(scene);
            var discovery = new GradingWorker.ExerciseDiscovery(assemblyPath != null ? GradingWorker.ExerciseDiscovery.LoadAssembly(assemblyPath) : CheckCommand.StarterAssembly);
            return MainGameWindow.OpenComparison(scene, discovery.Find(scene.Id));
        }
        if (frames == null) return RunUntilClosed(Open(), stdout);
        using var window = Open();
        var image = WindowExtras.ScriptedFrames.Run(window, frames.Value, null, view);
        PngWriter.Write(screenshot!, image);
        stdout.WriteLine(screenshot);
        return 0;
    }

    static int RunUntilClosed(MainGameWindow opened, TextWriter stdout)
    {
        using var window = opened;
        stdout.WriteLine($"Keys: {WindowExtras.HostControls.KeysLine}");
        window.Run(60.0);
        return 0;
    }
}
