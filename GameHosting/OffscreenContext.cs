using System.Runtime.InteropServices;
using GameFramework.Imaging;
using GameHosting.Native;
using OpenTK;
using OpenTK.Graphics;

namespace GameHosting;

/// <summary>
/// An OSMesa context (software GL, no display needed) wrapped into an OpenTK
/// <see cref="GraphicsContext"/> so that the ordinary <c>GL.*</c> calls work. Current on the creating thread.
/// On Windows, which has no OSMesa, a hidden WGL window with the same buffers (<see cref="WglOffscreen"/>).
/// </summary>
public sealed unsafe class OffscreenContext : IDisposable
{
    IntPtr context;
    byte* buffer;
    readonly WglOffscreen? wgl;
    readonly GraphicsContext openTK;

    public int Width { get; private set; }
    public int Height { get; private set; }
    /// <summary>Bits per channel of the accumulation buffer, 0 when the driver gave none.</summary>
    public int AccumulationBits { get; }

    public OffscreenContext(int width, int height)
    {
        CheckSize(width, height);
        OpenTKNative.Install();
        if (OperatingSystem.IsWindows())
        {
            wgl = new WglOffscreen(width, height);
            (context, AccumulationBits, Width, Height) = (wgl.Context, wgl.AccumulationBits, width, height);
            openTK = new GraphicsContext(new ContextHandle(context), Wgl.GetProcAddress, () => new ContextHandle(Wgl.GetCurrentContext()));
            return;
        }
        OSMesa.Load();
        // RGBA with 24-bit depth and 8-bit stencil; an accumulation buffer when the driver has one.
        AccumulationBits = 16;
        context = OSMesa.CreateContext(24, 8, AccumulationBits);
        if (context == IntPtr.Zero)
        {
            AccumulationBits = 0;
            context = OSMesa.CreateContext(24, 8, 0);
        }
        if (context == IntPtr.Zero) throw new OffscreenUnavailableException("OSMesaCreateContextExt failed: libOSMesa could not create an RGBA context");
        Resize(width, height);
        Live[context] = 0;
        openTK = new GraphicsContext(new ContextHandle(context), OSMesa.GetProcAddress, CurrentContext);
    }

    // OpenTK keeps one "which context is current" function for the whole process, the one the last external
    // context brought. OSMesa's answers for a window's GLX context too (the GL dispatch's current context is shared
    // by libOSMesa and Mesa's GLX), with a pointer that is no OSMesa context; so it is believed only for the
    // contexts made here, and otherwise GLX is asked (the native X11 window's contexts).
    static readonly System.Collections.Concurrent.ConcurrentDictionary<IntPtr, byte> Live = new();
    static readonly Lazy<IntPtr> GlxGetCurrentContext = new(() =>
        NativeLibrary.TryLoad("libGL.so.1", out var gl) && NativeLibrary.TryGetExport(gl, "glXGetCurrentContext", out var f) ? f : IntPtr.Zero);

    static ContextHandle CurrentContext()
    {
        IntPtr mesa = OSMesa.GetCurrentContext();
        if (mesa != IntPtr.Zero && Live.ContainsKey(mesa)) return new ContextHandle(mesa);
        IntPtr glx = GlxGetCurrentContext.Value;
        return new ContextHandle(glx == IntPtr.Zero ? IntPtr.Zero : ((delegate* unmanaged<IntPtr>)glx)());
    }

    /// <summary>Gives the context a new colour buffer of the given size and makes it current.</summary>
    public void Resize(int width, int height)
    {
        CheckSize(width, height);
        if (wgl != null)
        {
            wgl.Resize(width, height);
            (Width, Height) = (width, height);
            return;
        }
        var old = buffer;
        buffer = (byte*)NativeMemory.AllocZeroed((nuint)width * (nuint)height * 4);
        if (!OSMesa.MakeCurrent(context, buffer, width, height))
            throw new OffscreenUnavailableException($"OSMesaMakeCurrent failed for {width}x{height}");
        if (old != null) NativeMemory.Free(old);
        Width = width;
        Height = height;
    }

    public RgbaImage ReadPixels(bool keepAlpha = false) => FrameCapture.Read(Width, Height, keepAlpha);

    /// <summary>Sizes above this are refused: OSMesa's maximum viewport.</summary>
    public const int MaxSize = 16384;

    /// <exception cref="ArgumentOutOfRangeException">A side is outside 1..<see cref="MaxSize"/>.</exception>
    public static void CheckSize(int width, int height)
    {
        if (width <= 0 || height <= 0 || width > MaxSize || height > MaxSize)
            throw new ArgumentOutOfRangeException(width <= 0 || width > MaxSize ? nameof(width) : nameof(height),
                $"size {width}x{height} is not usable: width and height must be 1..{MaxSize}");
    }

    public void Dispose()
    {
        if (context == IntPtr.Zero) return;
        openTK.Dispose();
        if (wgl != null)
        {
            wgl.Dispose();
            context = IntPtr.Zero;
            return;
        }
        // Nothing current afterwards: OSMesaDestroyContext leaves the destroyed context current on this thread, and
        // OpenTK's GraphicsContext.CurrentContext (asked when a window is made on this thread later, with the
        // native X11 backend) would look that handle up among the live contexts and throw KeyNotFoundException.
        if (OSMesa.GetCurrentContext() == context) OSMesa.MakeCurrent(IntPtr.Zero, null, 0, 0);
        Live.TryRemove(context, out _);
        OSMesa.DestroyContext(context);
        context = IntPtr.Zero;
        NativeMemory.Free(buffer);
        buffer = null;
    }
}

/// <summary>libOSMesa loaded but cannot give a context (out of memory, a broken build): nothing can be rendered offscreen.</summary>
public sealed class OffscreenUnavailableException(string message) : InvalidOperationException(message);
