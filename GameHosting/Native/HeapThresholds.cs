using System.Runtime.InteropServices;

namespace GameHosting.Native;

/// <summary>
/// glibc's malloc tuned for a renderer: Mesa (llvmpipe) allocates and frees megabytes every frame (scene bins,
/// vertex buffers). With glibc's defaults the top of the heap is returned to the system whenever more than
/// 128 KiB is free (<c>M_TRIM_THRESHOLD</c>) and blocks above a threshold that moves with the program are mapped
/// and unmapped one by one (<c>M_MMAP_THRESHOLD</c>), so every frame pays for <c>brk</c>/<c>munmap</c> calls, page
/// faults and the kernel's zeroing of the pages it hands back: `bench` saw 4,803 <c>brk</c> calls in 3 s and full
/// frames whose rate depended on what ran before them. With the heap kept, a frame reuses the memory of the last
/// one (docs/benchmarks.md, "A stable full frame"). Called at start-up by the application's rendering commands
/// and by the grading worker. Freed memory then stays with the arena of the thread that
/// freed it, so the arenas are kept to two. Only on Linux with glibc; elsewhere this does nothing.
/// </summary>
public static unsafe class HeapThresholds
{
    const int MTrimThreshold = -1, MMmapThreshold = -3, MArenaMax = -8; // malloc.h
    /// <summary>Free heap kept before any is returned: 1 GiB, more than any render here frees at once.</summary>
    public const int TrimThreshold = 1 << 30;
    /// <summary>Blocks below 32 MiB come from the heap (32 MiB is the most glibc accepts on 64-bit; a full-size
    /// 800x600 colour buffer is 1.9 MB).</summary>
    public const int MmapThreshold = 32 << 20;

    /// <summary>At most two malloc arenas (glibc's default is eight per core): a heap that is kept, kept once per
    /// thread, made `check --all --reference` (an exercise per thread) peak at 842 MB instead of 600 MB.</summary>
    public const int ArenaMax = 2;

    /// <summary>Sets both thresholds; true when this is glibc and it took them.</summary>
    public static bool KeepHeap()
    {
        if (!OperatingSystem.IsLinux() || !NativeLibrary.TryLoad("libc.so.6", out var libc)) return false;
        // musl and other C libraries have no gnu_get_libc_version (nor mallopt's thresholds).
        if (!NativeLibrary.TryGetExport(libc, "gnu_get_libc_version", out _) || !NativeLibrary.TryGetExport(libc, "mallopt", out var address))
            return false;
        var mallopt = (delegate* unmanaged<int, int, int>)address;
        return (mallopt(MTrimThreshold, TrimThreshold) & mallopt(MMmapThreshold, MmapThreshold) & mallopt(MArenaMax, ArenaMax)) == 1;
    }
}
