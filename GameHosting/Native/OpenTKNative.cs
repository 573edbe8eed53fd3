using System.Reflection;
using System.Runtime.InteropServices;

namespace GameHosting.Native;

/// <summary>
/// OpenTK 2.0 names its native libraries the Windows way and relies on Mono's dllmap
/// (OpenTK.dll.config) to find them on Linux. .NET ignores dllmap, so on Linux this resolver does its job
/// (on Windows the names are the real ones). It also starts OpenTK's toolkit with a pinned backend.
/// </summary>
public static class OpenTKNative
{
    static readonly Dictionary<string, string[]> Map = new(StringComparer.OrdinalIgnoreCase)
    {
        ["opengl32.dll"] = ["libGL.so.1"],
        ["libGL.so.1"] = ["libGL.so.1"],
        ["glu32.dll"] = ["libGLU.so.1"],
        ["libX11"] = ["libX11.so.6"],
        ["libXi"] = ["libXi.so.6"],
        ["libXinerama"] = ["libXinerama.so.1"],
        ["libXxf86vm"] = ["libXxf86vm.so.1"],
        ["libXrandr.so.2"] = ["libXrandr.so.2"],
        ["libXcursor.so.1"] = ["libXcursor.so.1"],
        ["libc"] = ["libc.so.6"],
        ["libdrm"] = ["libdrm.so.2"],
        ["libinput"] = ["libinput.so.10"],
        ["libEGL.dll"] = ["libEGL.so.1"],
        ["libGLES.dll"] = ["libGLESv1_CM.so.1"],
        ["libGLESv2.dll"] = ["libGLESv2.so.2"],
        ["SDL2.dll"] = ["libSDL2-2.0.so.0"],
        ["openal32.dll"] = ["libopenal.so.1"],
    };

    static readonly Lock Gate = new();
    static bool installed;

    /// <summary>
    /// Installs the map for the OpenTK assembly (Linux) and starts OpenTK's toolkit with the platform's own
    /// backend (X11 on Linux, Win32 on Windows), never SDL2; safe to call more than once, from any thread.
    /// With <see cref="OpenTK.PlatformBackend.Default"/> OpenTK 2.0 picks SDL2 whenever libSDL2 is installed, even
    /// for offscreen work; SDL2 then prints "XDG_RUNTIME_DIR is invalid" on stderr and does not update a title
    /// with an em dash, so what a command prints would depend on what else the machine has. High resolution is
    /// OpenTK's default (on Windows the process is DPI aware, so an 800x600 window has 800x600 pixels).
    /// </summary>
    public static void Install()
    {
        lock (Gate)
        {
            if (installed) return;
            if (OperatingSystem.IsLinux()) NativeLibrary.SetDllImportResolver(typeof(OpenTK.Toolkit).Assembly, Resolve);
            // The first Init wins: every later Toolkit.Init() (GraphicsContext, GameWindow) returns this toolkit,
            // so it runs before anything of OpenTK's, under a lock another thread's Install waits for.
            OpenTK.Toolkit.Init(new OpenTK.ToolkitOptions { Backend = OpenTK.PlatformBackend.PreferNative, EnableHighResolution = true });
            installed = true;
        }
    }

    static IntPtr Resolve(string name, Assembly assembly, DllImportSearchPath? searchPath)
    {
        if (Map.TryGetValue(name, out var candidates))
            foreach (var candidate in candidates)
                if (NativeLibrary.TryLoad(candidate, out var handle))
                    return handle;
        // Unknown or missing: let the default probing try, and fail with its own message.
        return IntPtr.Zero;
    }
}
