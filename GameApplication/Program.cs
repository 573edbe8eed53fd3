using System.CommandLine;
using System.Globalization;
using GameApplication.Cli;

namespace GameApplication;

/// <summary>
/// The companion's command line. No arguments opens the chapter browser window on the first scene.
/// User errors exit 2, a missing system piece (libOSMesa, X display) exits 1, both with one line on stderr.
/// </summary>
public static class Program
{
    [STAThread]
    public static int Main(string[] args)
    {
        // What a student, an instructor or CI reads never depends on the machine's locale (LANG=de_DE
        // would print 98,750 % and parse 0,5).
        CultureInfo.DefaultThreadCurrentCulture = CultureInfo.DefaultThreadCurrentUICulture = CultureInfo.InvariantCulture;
        CultureInfo.CurrentCulture = CultureInfo.CurrentUICulture = CultureInfo.InvariantCulture;
        Interrupt.Install();
        if (args.Length == 0 || RenderingCommands.Contains(args[0])) GameHosting.Native.HeapThresholds.KeepHeap();
        return Run(args, Console.Out, Console.Error);
    }

    /// <summary>The commands that render, which keep glibc's heap: the window (also with no command) and the offscreen ones.</summary>
    public static readonly string[] RenderingCommands = ["window", "render", "check", "gallery", "view", "bench", "info"];

    /// <summary>Parses and runs one command line; the library's exceptions become one line on <paramref name="stderr"/> and an exit code.</summary>
    public static int Run(string[] args, TextWriter stdout, TextWriter stderr)
    {
        try
        {
            var parsed = BuildCommands().Parse(args);
            if (parsed.Errors.Count > 0)
            {
                // One line per mistake, naming the option and the value; --help is there for the rest.
                foreach (var error in parsed.Errors) stderr.WriteLine($"error: {ExitCodes.OneLine(error.Message)}");
                return ExitCodes.Usage;
            }
            // Ctrl+C is Interrupt's (it stops every command at once), not System.CommandLine's (which only cancels a token).
            return parsed.Invoke(new InvocationConfiguration { EnableDefaultExceptionHandler = false, ProcessTerminationTimeout = null, Output = stdout, Error = stderr });
        }
        catch (Exception e) when (ExitCodes.Of(e) is int code)
        {
            stderr.WriteLine(ExitCodes.Line(e));
            return code;
        }
    }

    static RootCommand BuildCommands()
    {
        var root = new RootCommand("OpenGL1X: the book's legacy OpenGL demos, in a window or rendered offscreen.");
        root.SetAction(r => WindowCommand.RunFirstScene(r.InvocationConfiguration.Output));
        // Every command the same way: a class in Cli/ (the grader's worker in Grading/) whose Build() gives the
        // command, its options and its action; the action writes to the invocation's writers, never to Console.
        root.Subcommands.Add(ListCommand.Build());
        root.Subcommands.Add(RenderCommand.Build());
        root.Subcommands.Add(WindowCommand.Build());
        root.Subcommands.Add(InfoCommand.Build());
        root.Subcommands.Add(CheckCommand.Build());
        root.Subcommands.Add(FingerprintCommand.Build());
        root.Subcommands.Add(GalleryCommand.Build());
        root.Subcommands.Add(DocsCommand.Build());
        root.Subcommands.Add(ObjInfoCommand.Build());
        root.Subcommands.Add(ViewCommand.Build());
        root.Subcommands.Add(BenchCommand.Build());
        root.Subcommands.Add(CompareCommand.Build());
        return root;
    }
}
