using GradingWorker;
using System.CommandLine;
using GameApplication.Grading;

namespace GameApplication.Cli;

/// <summary>
/// `fingerprint ASSEMBLY`: the fingerprint of every [Exercise] class of a built student project, one "id fingerprint"
/// line each, in the format of GameApplication/Grading/starter-fingerprints.txt. An instructor who changes a starter
/// writes the file anew from the freshly built Exercises/ (docs/exercises.md); `check` then knows the new starter.
/// </summary>
public static class FingerprintCommand
{
    public static Command Build()
    {
        var assembly = new Argument<string>("assembly") { Description = "A built student project, e.g. Exercises/bin/Debug/net10.0/MyExercises.dll." };
        var text = new Option<bool>("--text") { Description = "Print what each fingerprint is made of instead (the instructions that count)." };
        var command = new Command("fingerprint", "Print the starter fingerprint of every [Exercise] class of an assembly (how `check` tells an unchanged starter).")
            { assembly, text };
        command.SetAction(r => Run(r.GetValue(assembly)!, r.GetValue(text), r.InvocationConfiguration.Output));
        return command;
    }

    /// <exception cref="UserError">The file is missing, not a .NET assembly, or one of the companion's; the message names it.</exception>
    static int Run(string path, bool text, TextWriter stdout)
    {
        ExerciseDiscovery.CheckStudentAssembly(path);
        var fingerprints = text ? StarterFingerprint.Texts(path) : StarterFingerprint.Of(path);
        if (fingerprints.Count == 0) throw new UserError($"{path}: no class is marked [Exercise(\"<id>\")]");
        stdout.Write(StarterFingerprint.Format(fingerprints));
        return ExitCodes.Success;
    }
}
