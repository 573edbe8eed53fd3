using System.CommandLine;
using GameFramework;

namespace GameApplication.Cli;

/// <summary>`list`: every scene of the catalogue, one line each, in book order.</summary>
public static class ListCommand
{
    public static Command Build()
    {
        var command = new Command("list", "List every scene: id, book section, title (* marks an exercise).");
        command.SetAction(r => Run(r.InvocationConfiguration.Output));
        return command;
    }

    static int Run(TextWriter stdout)
    {
        foreach (var scene in SceneCatalog.All) stdout.WriteLine(Line(scene));
        return 0;
    }

    public static string Line(SceneInfo s) => $"{s.Id,-32}  {s.Section,-8}  {s.Title}{(s.IsExercise ? "  *exercise" : "")}";
}
