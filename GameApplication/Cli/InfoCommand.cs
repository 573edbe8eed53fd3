using System.CommandLine;
using GameHosting;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Cli;

/// <summary>`info`: which GL the offscreen renders (and so the goldens) come from on this machine.</summary>
public static class InfoCommand
{
    public static Command Build()
    {
        var command = new Command("info", "Print GL vendor, renderer and version of the offscreen context.");
        command.SetAction(r => Run(r.InvocationConfiguration.Output));
        return command;
    }

    // No libOSMesa, or a library that is not one, throws from the context; Program.Run makes it one line and exit 1.
    static int Run(TextWriter stdout)
    {
        using var context = new OffscreenContext(1, 1);
        stdout.WriteLine($"vendor:   {GL.GetString(StringName.Vendor)}");
        stdout.WriteLine($"renderer: {GL.GetString(StringName.Renderer)}");
        stdout.WriteLine($"version:  {GL.GetString(StringName.Version)}");
        stdout.WriteLine($"accumulation buffer: {(context.AccumulationBits > 0 ? $"{context.AccumulationBits} bits per channel" : "none")}");
        return 0;
    }
}
