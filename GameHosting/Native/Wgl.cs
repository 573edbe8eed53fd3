using System.Runtime.InteropServices;

namespace GameHosting.Native;

/// <summary>
/// The few Win32 and WGL calls the Windows offscreen host needs (GameHosting/WglOffscreen.cs): a hidden window,
/// its pixel format (WGL_ARB_pixel_format) and a context. Loaded at run time with <see cref="NativeLibrary"/>,
/// as OSMesa is on Linux.
/// </summary>
internal static unsafe class Wgl
{
    // WGL_ARB_pixel_format attribute names.
    public const int DrawToWindow = 0x2001, SupportOpenGL = 0x2010, DoubleBuffer = 0x2011, PixelType = 0x2013, TypeRgba = 0x202B,
        RedBits = 0x2015, GreenBits = 0x2017, BlueBits = 0x2019, AlphaBits = 0x201B,
        AccumRedBits = 0x201E, AccumGreenBits = 0x201F, AccumBlueBits = 0x2020, AccumAlphaBits = 0x2021,
        DepthBits = 0x2022, StencilBits = 0x2023, SampleBuffers = 0x2041;

    const uint PfdDrawToWindow = 0x4, PfdSupportOpenGL = 0x20, PfdDoubleBuffer = 0x1;
    const uint WsPopup = 0x80000000, WsClipSiblings = 0x04000000, WsClipChildren = 0x02000000;
    const uint SwpNoMove = 0x2, SwpNoZOrder = 0x4, SwpNoActivate = 0x10;

    static readonly Lock Gate = new();
    static IntPtr opengl32;
    static delegate* unmanaged<uint, char*, char*, uint, int, int, int, int, IntPtr, IntPtr, IntPtr, IntPtr, IntPtr> createWindowEx;
    static delegate* unmanaged<IntPtr, int> destroyWindow;
    static delegate* unmanaged<IntPtr, IntPtr, int, int, int, int, uint, int> setWindowPos;
    static delegate* unmanaged<IntPtr, int, uint, PixelFormatDescriptor*, int> describePixelFormat;
    static delegate* unmanaged<IntPtr, IntPtr> getDC;
    static delegate* unmanaged<IntPtr, IntPtr, int> releaseDC;
    static delegate* unmanaged<IntPtr, PixelFormatDescriptor*, int> choosePixelFormat;
    static delegate* unmanaged<IntPtr, int, PixelFormatDescriptor*, int> setPixelFormat;
    static delegate* unmanaged<IntPtr, IntPtr> createContext;
    static delegate* unmanaged<IntPtr, IntPtr, int> makeCurrent;
    static delegate* unmanaged<IntPtr, int> deleteContext;
    static delegate* unmanaged<IntPtr> getCurrentContext;
    static delegate* unmanaged<byte*, IntPtr> getProcAddress;
    static delegate* unmanaged<uint> getLastError;

    /// <summary>Loads user32, gdi32 and opengl32 once.</summary>
    /// <exception cref="DllNotFoundException">A system library is missing (not a Windows that has OpenGL).</exception>
    public static void Load()
    {
        lock (Gate)
        {
            if (opengl32 != IntPtr.Zero) return;
            IntPtr user32 = NativeLibrary.Load("user32.dll"), gdi32 = NativeLibrary.Load("gdi32.dll"),
                kernel32 = NativeLibrary.Load("kernel32.dll"), gl = NativeLibrary.Load("opengl32.dll");
            createWindowEx = (delegate* unmanaged<uint, char*, char*, uint, int, int, int, int, IntPtr, IntPtr, IntPtr, IntPtr, IntPtr>)NativeLibrary.GetExport(user32, "CreateWindowExW");
            destroyWindow = (delegate* unmanaged<IntPtr, int>)NativeLibrary.GetExport(user32, "DestroyWindow");
            setWindowPos = (delegate* unmanaged<IntPtr, IntPtr, int, int, int, int, uint, int>)NativeLibrary.GetExport(user32, "SetWindowPos");
            describePixelFormat = (delegate* unmanaged<IntPtr, int, uint, PixelFormatDescriptor*, int>)NativeLibrary.GetExport(gdi32, "DescribePixelFormat");
            getDC = (delegate* unmanaged<IntPtr, IntPtr>)NativeLibrary.GetExport(user32, "GetDC");
            releaseDC = (delegate* unmanaged<IntPtr, IntPtr, int>)NativeLibrary.GetExport(user32, "ReleaseDC");
            choosePixelFormat = (delegate* unmanaged<IntPtr, PixelFormatDescriptor*, int>)NativeLibrary.GetExport(gdi32, "ChoosePixelFormat");
            setPixelFormat = (delegate* unmanaged<IntPtr, int, PixelFormatDescriptor*, int>)NativeLibrary.GetExport(gdi32, "SetPixelFormat");
            createContext = (delegate* unmanaged<IntPtr, IntPtr>)NativeLibrary.GetExport(gl, "wglCreateContext");
            makeCurrent = (delegate* unmanaged<IntPtr, IntPtr, int>)NativeLibrary.GetExport(gl, "wglMakeCurrent");
            deleteContext = (delegate* unmanaged<IntPtr, int>)NativeLibrary.GetExport(gl, "wglDeleteContext");
            getCurrentContext = (delegate* unmanaged<IntPtr>)NativeLibrary.GetExport(gl, "wglGetCurrentContext");
            getProcAddress = (delegate* unmanaged<byte*, IntPtr>)NativeLibrary.GetExport(gl, "wglGetProcAddress");
            getLastError = (delegate* unmanaged<uint>)NativeLibrary.GetExport(kernel32, "GetLastError");
            opengl32 = gl;
        }
    }

    public static uint LastError => getLastError();

    /// <summary>A hidden borderless top-level window of the predefined STATIC class (no class of our own to register): never shown.</summary>
    public static IntPtr CreateHiddenWindow(int width, int height)
    {
        fixed (char* className = "STATIC", title = "OpenGL1X offscreen")
            return createWindowEx(0, className, title, WsPopup | WsClipSiblings | WsClipChildren, 0, 0, width, height,
                IntPtr.Zero, IntPtr.Zero, IntPtr.Zero, IntPtr.Zero);
    }

    /// <summary>A borderless window's client area is the whole window.</summary>
    public static bool SetWindowSize(IntPtr window, int width, int height) =>
        setWindowPos(window, IntPtr.Zero, 0, 0, width, height, SwpNoMove | SwpNoZOrder | SwpNoActivate) != 0;

    /// <summary>Sets a pixel format chosen by number (wglChoosePixelFormatARB); a window's format can be set only once.</summary>
    public static bool SetPixelFormat(IntPtr dc, int format)
    {
        var pfd = new PixelFormatDescriptor { Size = (ushort)sizeof(PixelFormatDescriptor), Version = 1 };
        return describePixelFormat(dc, format, (uint)sizeof(PixelFormatDescriptor), &pfd) != 0 && setPixelFormat(dc, format, &pfd) != 0;
    }

    public static void DestroyWindow(IntPtr window) => destroyWindow(window);
    public static IntPtr GetDC(IntPtr window) => getDC(window);
    public static void ReleaseDC(IntPtr window, IntPtr dc) => releaseDC(window, dc);

    /// <summary>Gives the window's DC a plain RGBA pixel format: enough for a context that can load the WGL_ARB extensions.</summary>
    public static bool SetBasicPixelFormat(IntPtr dc)
    {
        var pfd = new PixelFormatDescriptor
        {
            Size = (ushort)sizeof(PixelFormatDescriptor), Version = 1,
            Flags = PfdDrawToWindow | PfdSupportOpenGL | PfdDoubleBuffer,
            ColorBits = 32, AlphaBits = 8, DepthBits = 24, StencilBits = 8,
        };
        int format = choosePixelFormat(dc, &pfd);
        return format != 0 && setPixelFormat(dc, format, &pfd) != 0;
    }

    public static IntPtr CreateContext(IntPtr dc) => createContext(dc);
    public static bool MakeCurrent(IntPtr dc, IntPtr context) => makeCurrent(dc, context) != 0;
    public static void DeleteContext(IntPtr context) => deleteContext(context);
    public static IntPtr GetCurrentContext() => getCurrentContext();

    /// <summary>
    /// A GL or WGL function of the current context: wglGetProcAddress knows only extensions and GL above 1.1
    /// (it returns 0 or, on some drivers, 1, 2, 3 or -1 for the rest); GL 1.1 comes from opengl32.dll itself.
    /// </summary>
    public static IntPtr GetProcAddress(string name)
    {
        int length = System.Text.Encoding.ASCII.GetByteCount(name);
        byte* ascii = stackalloc byte[length + 1];
        System.Text.Encoding.ASCII.GetBytes(name, new Span<byte>(ascii, length));
        ascii[length] = 0;
        IntPtr address = getProcAddress(ascii);
        if (address is >= -1 and <= 3)
            address = NativeLibrary.TryGetExport(opengl32, name, out var exported) ? exported : IntPtr.Zero;
        return address;
    }

    [StructLayout(LayoutKind.Sequential)]
    struct PixelFormatDescriptor
    {
        public ushort Size, Version;
        public uint Flags;
        public byte PixelType, ColorBits, RedBits, RedShift, GreenBits, GreenShift, BlueBits, BlueShift, AlphaBits, AlphaShift,
            AccumBits, AccumRedBits, AccumGreenBits, AccumBlueBits, AccumAlphaBits, DepthBits, StencilBits, AuxBuffers, LayerType, Reserved;
        public uint LayerMask, VisibleMask, DamageMask;
    }
}

/// <summary>WGL_ARB_pixel_format, loaded through wglGetProcAddress while a context is current.</summary>
internal sealed unsafe class WglPixelFormats
{
    readonly delegate* unmanaged<IntPtr, int*, float*, uint, int*, uint*, int> choosePixelFormat;
    readonly delegate* unmanaged<IntPtr, int, int, uint, int*, int*, int> getPixelFormatAttribs;

    WglPixelFormats(IntPtr choose, IntPtr describe)
    {
        choosePixelFormat = (delegate* unmanaged<IntPtr, int*, float*, uint, int*, uint*, int>)choose;
        getPixelFormatAttribs = (delegate* unmanaged<IntPtr, int, int, uint, int*, int*, int>)describe;
    }

    /// <summary>The functions, or null when the driver lacks them.</summary>
    public static WglPixelFormats? TryLoad()
    {
        IntPtr choose = Wgl.GetProcAddress("wglChoosePixelFormatARB"), describe = Wgl.GetProcAddress("wglGetPixelFormatAttribivARB");
        return choose == IntPtr.Zero || describe == IntPtr.Zero ? null : new WglPixelFormats(choose, describe);
    }

    /// <summary>Up to 256 pixel formats that meet the (attribute, minimum) pairs.</summary>
    public int[] Choose(IntPtr dc, ReadOnlySpan<int> attributes)
    {
        var list = new int[attributes.Length + 1];
        attributes.CopyTo(list);
        var formats = new int[256];
        uint count;
        fixed (int* a = list, f = formats)
            if (choosePixelFormat(dc, a, null, (uint)formats.Length, f, &count) == 0) return [];
        return formats[..(int)Math.Min(count, (uint)formats.Length)];
    }

    /// <summary>The values of <paramref name="attributes"/> for one format; empty when the driver does not know one of them.</summary>
    public int[] Describe(IntPtr dc, int format, ReadOnlySpan<int> attributes)
    {
        var values = new int[attributes.Length];
        fixed (int* a = attributes, v = values)
            if (getPixelFormatAttribs(dc, format, 0, (uint)attributes.Length, a, v) == 0) return [];
        return values;
    }
}
