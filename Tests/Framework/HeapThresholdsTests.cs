using GameHosting.Native;

namespace Tests.Framework;

/// <summary>The rendering commands keep glibc's heap (docs/benchmarks.md, "A stable full frame").</summary>
public class HeapThresholdsTests
{
    [Test]
    public void GlibcTakesBothThresholds()
    {
        if (!OperatingSystem.IsLinux()) Assert.Ignore("glibc's mallopt: Linux only (elsewhere KeepHeap does nothing)");
        Assert.That(HeapThresholds.KeepHeap(), Is.True, "mallopt refused M_TRIM_THRESHOLD, M_MMAP_THRESHOLD (32 MiB is glibc's most on 64-bit) or M_ARENA_MAX");
    }

    [Test]
    public void EveryRenderingCommandIsACommand()
    {
        foreach (var name in GameApplication.Program.RenderingCommands)
            Assert.That(GameApplication.Program.Run([name, "--help"], TextWriter.Null, TextWriter.Null), Is.Zero, name);
    }
}
