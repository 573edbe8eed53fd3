using System.Runtime.InteropServices;

namespace GameHosting.Native;

/// <summary>Mesa's off-screen GL (libOSMesa), loaded at run time so a missing library is a clear error.</summary>
internal static unsafe class OSMesa
{
    public const int RGBA = 0x1908;          // GL_RGBA
    public const int UnsignedByte = 0x1401;  // GL_UNSIGNED_BYTE

    /// <summary>The library to load; OPENGL1X_OSMESA names another one (a custom Mesa build, or a test of the error).</summary>
    static readonly string[] LibraryNames = ["libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"];
    static IntPtr library;

    static delegate* unmanaged<int, int, int, int, IntPtr, IntPtr> createContextExt;
    static delegate* unmanaged<IntPtr, void*, int, int, int, byte> makeCurrent;
    static delegate* unmanaged<IntPtr, void> destroyContext;
    static delegate* unmanaged<IntPtr> getCurrentContext;
    static delegate* unmanaged<byte*, IntPtr> getProcAddress;

    public static void Load()
    {
        if (library != IntPtr.Zero) return;
        string? custom = Environment.GetEnvironmentVariable("OPENGL1X_OSMESA") is { Length: > 0 } c ? c : null;
        IntPtr handle = custom != null ? LoadNamed(custom) : LoadInstalled();
        createContextExt = (delegate* unmanaged<int, int, int, int, IntPtr, IntPtr>)Export(handle, custom, "OSMesaCreateContextExt");
        makeCurrent = (delegate* unmanaged<IntPtr, void*, int, int, int, byte>)Export(handle, custom, "OSMesaMakeCurrent");
        destroyContext = (delegate* unmanaged<IntPtr, void>)Export(handle, custom, "OSMesaDestroyContext");
        getCurrentContext = (delegate* unmanaged<IntPtr>)Export(handle, custom, "OSMesaGetCurrentContext");
        getProcAddress = (delegate* unmanaged<byte*, IntPtr>)Export(handle, custom, "OSMesaGetProcAddress");
        library = handle;
    }

    /// <exception cref="DllNotFoundException">None of the usual names loads.</exception>
    static IntPtr LoadInstalled()
    {
        foreach (var name in LibraryNames)
            if (NativeLibrary.TryLoad(name, out var handle)) return handle;
        throw new DllNotFoundException("libOSMesa is not installed: run `sudo apt-get install libosmesa6`");
    }

    /// <summary>The library OPENGL1X_OSMESA names: a missing file and a file that is no library are told apart from "not installed".</summary>
    /// <exception cref="DllNotFoundException">The path does not exist or does not load.</exception>
    static IntPtr LoadNamed(string path)
    {
        bool isPath = path.Contains('/');
        if (isPath && !File.Exists(path))
            throw new DllNotFoundException($"OPENGL1X_OSMESA={path}: no such file");
        try { return NativeLibrary.Load(path); }
        catch (Exception e) when (e is DllNotFoundException or BadImageFormatException)
        {
            throw new DllNotFoundException(isPath
                ? $"OPENGL1X_OSMESA={path}: not a loadable shared library"
                : $"OPENGL1X_OSMESA={path}: no library of that name is installed (the usual one comes with `sudo apt-get install libosmesa6`)");
        }
    }

    /// <exception cref="EntryPointNotFoundException">The library loaded but is not OSMesa.</exception>
    static IntPtr Export(IntPtr handle, string? custom, string name) =>
        NativeLibrary.TryGetExport(handle, name, out var address) ? address
            : throw new EntryPointNotFoundException($"{(custom != null ? $"OPENGL1X_OSMESA={custom}" : "libOSMesa")}: not an OSMesa library (it has no {name})");

    public static IntPtr CreateContext(int depthBits, int stencilBits, int accumBits) =>
        createContextExt(RGBA, depthBits, stencilBits, accumBits, IntPtr.Zero);

    public static bool MakeCurrent(IntPtr context, void* buffer, int width, int height) =>
        makeCurrent(context, buffer, UnsignedByte, width, height) != 0;

    public static void DestroyContext(IntPtr context) => destroyContext(context);

    public static IntPtr GetCurrentContext() => getCurrentContext();

    public static IntPtr GetProcAddress(string name)
    {
        int length = System.Text.Encoding.ASCII.GetByteCount(name);
        byte* ascii = stackalloc byte[length + 1];
        System.Text.Encoding.ASCII.GetBytes(name, new Span<byte>(ascii, length));
        ascii[length] = 0;
        return getProcAddress(ascii);
    }
}
