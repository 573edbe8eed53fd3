using System.Reflection;
using System.Runtime.InteropServices;

namespace GameHosting.Native;

/// <summary>
/// OpenTK 2.0 names its native libraries the Windows way and relies on Mono's dllmap
/// (OpenTK.dll.config) to find them on Linux. .NET ignores dllmap, so this resolver does its job.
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

    static int installed;

    /// <summary>Installs the map for the OpenTK assembly; safe to call more than once.</summary>
    public static void Install()
    {
        if (Interlocked.Exchange(ref installed, 1) == 1) return;
        NativeLibrary.SetDllImportResolver(typeof(OpenTK.Toolkit).Assembly, Resolve);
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
