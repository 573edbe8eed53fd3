using System.Runtime.InteropServices;
using System.Text;

namespace GameApplication;

/// <summary>
/// The window title as UTF-8 for X11 desktops. OpenTK 2.0's X11 backend sets only WM_NAME (XStoreName), whose
/// type says Latin-1 while .NET hands it UTF-8 bytes, so a window manager shows the title's em dash as "â€”".
/// _NET_WM_NAME (type UTF8_STRING) is what EWMH window managers show first; it is set beside WM_NAME on every
/// scene switch, on a connection of its own (a property can be set on any client's window).
/// </summary>
static unsafe class X11WindowTitle
{
    static readonly Lock Gate = new();
    static IntPtr display, netWmName, utf8String;
    static delegate* unmanaged<IntPtr, IntPtr, IntPtr, IntPtr, int, int, byte*, int, int> changeProperty;
    static delegate* unmanaged<IntPtr, int> flush;
    static bool unavailable;

    /// <summary>Sets _NET_WM_NAME of the X window <paramref name="window"/>; does nothing off Linux or without libX11.</summary>
    public static void Set(IntPtr window, string title)
    {
        if (!OperatingSystem.IsLinux() || window == IntPtr.Zero) return;
        lock (Gate)
        {
            if (!Open()) return;
            var bytes = Encoding.UTF8.GetBytes(title);
            fixed (byte* data = bytes)
                changeProperty(display, window, netWmName, utf8String, 8, 0 /* PropModeReplace */, data, bytes.Length);
            flush(display);
        }
    }

    static bool Open()
    {
        if (display != IntPtr.Zero) return true;
        if (unavailable || !NativeLibrary.TryLoad("libX11.so.6", out var x11)) { unavailable = true; return false; }
        var openDisplay = (delegate* unmanaged<byte*, IntPtr>)NativeLibrary.GetExport(x11, "XOpenDisplay");
        var internAtom = (delegate* unmanaged<IntPtr, byte*, int, IntPtr>)NativeLibrary.GetExport(x11, "XInternAtom");
        changeProperty = (delegate* unmanaged<IntPtr, IntPtr, IntPtr, IntPtr, int, int, byte*, int, int>)NativeLibrary.GetExport(x11, "XChangeProperty");
        flush = (delegate* unmanaged<IntPtr, int>)NativeLibrary.GetExport(x11, "XFlush");
        IntPtr opened = openDisplay(null);
        if (opened == IntPtr.Zero) { unavailable = true; return false; }
        fixed (byte* name = "_NET_WM_NAME\0"u8, type = "UTF8_STRING\0"u8)
        {
            netWmName = internAtom(opened, name, 0);
            utf8String = internAtom(opened, type, 0);
        }
        display = opened;
        return true;
    }
}
