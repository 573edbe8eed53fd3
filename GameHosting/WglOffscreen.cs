using GameHosting.Native;

namespace GameHosting;

/// <summary>
/// The offscreen surface on Windows, where there is no OSMesa: a hidden window of the requested size whose
/// pixel format has the buffers the OSMesa context has (RGBA8, 24-bit depth, 8-bit stencil, no multisampling
/// and, where the driver has one, a 16-bit-per-channel accumulation buffer), drawn into and read back from its
/// back buffer, never shown. Not a framebuffer object: an FBO has no accumulation buffer (glAccum is an error
/// while one is bound) and 1.11's motion blur accumulates; with the window's own buffers a scene's GL calls
/// are the plain 1.x calls on the default framebuffer, as under OSMesa. Not a pbuffer: under Wine 8 with Mesa's
/// software GLX, drawing into an RGBA8 WGL pbuffer ends the process at the first glFinish (X error BadMatch in
/// X_ShmPutImage); the hidden window's back buffer does not.
/// A window's pixel format is set once, so a first hidden window with a plain format gives the context that
/// loads WGL_ARB_pixel_format. <see cref="OffscreenContext"/> wraps it for OpenTK.
/// </summary>
internal sealed class WglOffscreen : IDisposable
{
    IntPtr window, dc;

    public IntPtr Context { get; private set; }
    /// <summary>Bits per channel of the pixel format's accumulation buffer, 0 when the driver has none.</summary>
    public int AccumulationBits { get; }

    static readonly int[] Described =
    [
        Wgl.RedBits, Wgl.GreenBits, Wgl.BlueBits, Wgl.AlphaBits, Wgl.DepthBits, Wgl.StencilBits,
        Wgl.AccumRedBits, Wgl.AccumGreenBits, Wgl.AccumBlueBits, Wgl.AccumAlphaBits, Wgl.SampleBuffers,
    ];

    /// <exception cref="OffscreenUnavailableException">The driver has no such pixel format, or a call fails.</exception>
    public WglOffscreen(int width, int height)
    {
        Wgl.Load();
        try
        {
            int format;
            (format, AccumulationBits) = ChoosePixelFormat();
            window = Wgl.CreateHiddenWindow(width, height);
            if (window == IntPtr.Zero) throw Fail($"CreateWindowEx of a hidden {width}x{height} window");
            dc = Wgl.GetDC(window);
            if (dc == IntPtr.Zero || !Wgl.SetPixelFormat(dc, format)) throw Fail("SetPixelFormat on the hidden window");
            Context = Wgl.CreateContext(dc);
            if (Context == IntPtr.Zero || !Wgl.MakeCurrent(dc, Context)) throw Fail("wglCreateContext on the hidden window");
        }
        catch
        {
            Dispose();
            throw;
        }
    }

    /// <summary>
    /// RGBA8, depth 24, stencil 8, no multisampling, double-buffered, exactly (wglChoosePixelFormatARB takes the
    /// numbers as minimums and may sort 32-bit depth or multisampling first, which would change the picture); an
    /// accumulation buffer of 16 bits a channel preferred, as OSMesa's, then any, then none.
    /// </summary>
    static (int Format, int AccumBits) ChoosePixelFormat()
    {
        IntPtr bootstrapWindow = Wgl.CreateHiddenWindow(1, 1), bootstrapDC = IntPtr.Zero, bootstrap = IntPtr.Zero;
        try
        {
            if (bootstrapWindow == IntPtr.Zero) throw Fail("CreateWindowEx of the hidden window");
            bootstrapDC = Wgl.GetDC(bootstrapWindow);
            if (bootstrapDC == IntPtr.Zero || !Wgl.SetBasicPixelFormat(bootstrapDC)) throw Fail("SetPixelFormat on the hidden window");
            bootstrap = Wgl.CreateContext(bootstrapDC);
            if (bootstrap == IntPtr.Zero || !Wgl.MakeCurrent(bootstrapDC, bootstrap)) throw Fail("wglCreateContext on the hidden window");
            var formats = WglPixelFormats.TryLoad()
                ?? throw new OffscreenUnavailableException("the OpenGL driver has no WGL_ARB_pixel_format: nothing can be rendered offscreen");
            int[] wanted =
            [
                Wgl.DrawToWindow, 1, Wgl.SupportOpenGL, 1, Wgl.DoubleBuffer, 1, Wgl.PixelType, Wgl.TypeRgba,
                Wgl.RedBits, 8, Wgl.GreenBits, 8, Wgl.BlueBits, 8, Wgl.AlphaBits, 8, Wgl.DepthBits, 24, Wgl.StencilBits, 8,
            ];
            int best = 0, bestScore = -1, bestAccum = 0;
            foreach (int format in formats.Choose(bootstrapDC, wanted))
            {
                var v = formats.Describe(bootstrapDC, format, Described);
                if (v.Length != Described.Length || v[0] != 8 || v[1] != 8 || v[2] != 8 || v[3] != 8 || v[4] != 24 || v[5] != 8 || v[10] != 0) continue;
                int accum = Math.Min(Math.Min(v[6], v[7]), Math.Min(v[8], v[9]));
                int score = accum == 16 ? 2 : accum > 0 ? 1 : 0;
                if (score > bestScore) (best, bestScore, bestAccum) = (format, score, accum);
            }
            return best != 0 ? (best, bestAccum)
                : throw new OffscreenUnavailableException("the OpenGL driver has no pixel format with RGBA8, 24-bit depth and 8-bit stencil: nothing can be rendered offscreen");
        }
        finally
        {
            if (bootstrap != IntPtr.Zero) { Wgl.MakeCurrent(IntPtr.Zero, IntPtr.Zero); Wgl.DeleteContext(bootstrap); }
            if (bootstrapDC != IntPtr.Zero) Wgl.ReleaseDC(bootstrapWindow, bootstrapDC);
            if (bootstrapWindow != IntPtr.Zero) Wgl.DestroyWindow(bootstrapWindow);
        }
    }

    /// <summary>The window at the new size; the context, its objects and its pixel format are kept.</summary>
    public void Resize(int width, int height)
    {
        if (!Wgl.SetWindowSize(window, width, height)) throw Fail($"SetWindowPos to {width}x{height}");
    }

    static OffscreenUnavailableException Fail(string what) =>
        new($"{what} failed (Windows error {Wgl.LastError}): nothing can be rendered offscreen");

    public void Dispose()
    {
        if (Context != IntPtr.Zero)
        {
            if (Wgl.GetCurrentContext() == Context) Wgl.MakeCurrent(IntPtr.Zero, IntPtr.Zero);
            Wgl.DeleteContext(Context);
            Context = IntPtr.Zero;
        }
        if (dc != IntPtr.Zero) Wgl.ReleaseDC(window, dc);
        if (window != IntPtr.Zero) Wgl.DestroyWindow(window);
        window = dc = IntPtr.Zero;
    }
}
