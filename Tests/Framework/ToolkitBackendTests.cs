using GameHosting;
using Tests.Support;

namespace Tests.Framework;

/// <summary>
/// OpenTK's toolkit is pinned to the platform's own backend (GameHosting/Native/OpenTKNative.cs): with
/// OpenTK 2.0's default it takes SDL2 whenever libSDL2 is installed, and then every command prints an
/// "XDG_RUNTIME_DIR is invalid" line on stderr. CI installs libSDL2 so these would fail without the pin.
/// </summary>
public class ToolkitBackendTests
{
    [Test]
    public void TheToolkitNeverTakesSdl2()
    {
        using (new OffscreenContext(4, 4)) { }
        Assert.Multiple(() =>
        {
            Assert.That(OpenTK.Configuration.RunningOnSdl2, Is.False, "OpenTK chose its SDL2 backend");
            if (OperatingSystem.IsLinux())
                Assert.That(File.ReadLines("/proc/self/maps").Where(l => l.Contains("libSDL2", StringComparison.Ordinal)), Is.Empty,
                    "libSDL2 is loaded in a process that rendered offscreen");
        });
    }

    [Test]
    public void AnOffscreenCommandWithoutADisplayPrintsNothingOnStderr()
    {
        // SDL2's video start-up, finding no X display, tries Wayland and complains about the missing
        // XDG_RUNTIME_DIR (CI runs as root without one); an offscreen command needs neither.
        var result = Cli.Run(new Dictionary<string, string?> { ["XDG_RUNTIME_DIR"] = null, ["DISPLAY"] = null }, "info");
        Assert.Multiple(() =>
        {
            Assert.That(result.ExitCode, Is.Zero, result.Stderr);
            Assert.That(result.Stderr, Is.Empty);
        });
    }
}
