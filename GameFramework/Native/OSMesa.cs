using System.Runtime.InteropServices;

namespace GameFramework.Native;

/// <summary>Mesa's off-screen GL (libOSMesa), loaded at run time so a missing library is a clear error.</summary>
internal static unsafe class OSMesa
{
    public const int RGBA = 0x1908;          // GL_RGBA
    public const int UnsignedByte = 0x1401;  // GL_UNSIGNED_BYTE

    /// <summary>The library to load; OPENGL1X_OSMESA names another one (a custom Mesa build, or a test of the error).</summary>
    static string[] LibraryNames =>
        Environment.GetEnvironmentVariable("OPENGL1X_OSMESA") is { Length: > 0 } custom
            ? [custom]
            : ["libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"];
    static IntPtr library;

    static delegate* unmanaged<int, int, int, int, IntPtr, IntPtr> createContextExt;
    static delegate* unmanaged<IntPtr, void*, int, int, int, byte> makeCurrent;
    static delegate* unmanaged<IntPtr, void> destroyContext;
    static delegate* unmanaged<IntPtr> getCurrentContext;
    static delegate* unmanaged<byte*, IntPtr> getProcAddress;

    public static void Load()
    {
        if (library != IntPtr.Zero) return;
        IntPtr handle = IntPtr.Zero;
        foreach (var name in LibraryNames)
            if (NativeLibrary.TryLoad(name, out handle)) break;
        if (handle == IntPtr.Zero)
            throw new EnvironmentError("libOSMesa is not installed: run `sudo apt-get install libosmesa6`.");
        createContextExt = (delegate* unmanaged<int, int, int, int, IntPtr, IntPtr>)NativeLibrary.GetExport(handle, "OSMesaCreateContextExt");
        makeCurrent = (delegate* unmanaged<IntPtr, void*, int, int, int, byte>)NativeLibrary.GetExport(handle, "OSMesaMakeCurrent");
        destroyContext = (delegate* unmanaged<IntPtr, void>)NativeLibrary.GetExport(handle, "OSMesaDestroyContext");
        getCurrentContext = (delegate* unmanaged<IntPtr>)NativeLibrary.GetExport(handle, "OSMesaGetCurrentContext");
        getProcAddress = (delegate* unmanaged<byte*, IntPtr>)NativeLibrary.GetExport(handle, "OSMesaGetProcAddress");
        library = handle;
    }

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
