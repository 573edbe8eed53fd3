using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.WindowExtras;

/// <summary>
/// A framebuffer object with a depth-stencil buffer for the scenes that need a stencil buffer
/// (<see cref="SceneInfo.NeedsStencil"/>) when the window's visual has none. OpenTK 2.0 asks GLX for a stencil
/// buffer only together with stereo (X11GraphicsMode.SelectFBConfig adds GLX_STENCIL_SIZE under
/// <c>if (mode.Stereo)</c>), so on X11 the window has none. The scene is drawn into the target, the size of the
/// window, and copied to the window: its own GL calls are the same 1.x calls either way, and its frame equals the
/// offscreen one. The accumulation buffer (motion blur) is the window's own, which an FBO has not.
/// </summary>
internal sealed class StencilTarget
{
    int framebuffer, color, depth, width, height;
    bool? windowHasStencil;

    /// <summary>Reads the window's stencil bits once, with its context current: the visual's, fixed for the window's life.</summary>
    public void ReadWindowStencil() => windowHasStencil ??= GL.GetInteger(GetPName.StencilBits) > 0;

    public bool Needed(SceneInfo scene) => scene.NeedsStencil && windowHasStencil == false;

    /// <summary>Runs <paramref name="render"/> into the target and copies its frame to the window.</summary>
    public void Render(int w, int h, Action render)
    {
        Bind(w, h);
        render();
        GL.BindFramebuffer(FramebufferTarget.ReadFramebuffer, framebuffer);
        GL.BindFramebuffer(FramebufferTarget.DrawFramebuffer, 0);
        GL.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, ClearBufferMask.ColorBufferBit, BlitFramebufferFilter.Nearest);
        GL.BindFramebuffer(FramebufferTarget.Framebuffer, 0);
    }

    void Bind(int w, int h)
    {
        if (framebuffer == 0 || width != w || height != h)
        {
            Delete();
            framebuffer = GL.GenFramebuffer();
            color = GL.GenRenderbuffer();
            depth = GL.GenRenderbuffer();
            GL.BindFramebuffer(FramebufferTarget.Framebuffer, framebuffer);
            GL.BindRenderbuffer(RenderbufferTarget.Renderbuffer, color);
            GL.RenderbufferStorage(RenderbufferTarget.Renderbuffer, RenderbufferStorage.Rgba8, w, h);
            GL.FramebufferRenderbuffer(FramebufferTarget.Framebuffer, FramebufferAttachment.ColorAttachment0, RenderbufferTarget.Renderbuffer, color);
            GL.BindRenderbuffer(RenderbufferTarget.Renderbuffer, depth);
            GL.RenderbufferStorage(RenderbufferTarget.Renderbuffer, RenderbufferStorage.Depth24Stencil8, w, h);
            GL.FramebufferRenderbuffer(FramebufferTarget.Framebuffer, FramebufferAttachment.DepthStencilAttachment, RenderbufferTarget.Renderbuffer, depth);
            GL.BindRenderbuffer(RenderbufferTarget.Renderbuffer, 0);
            var status = GL.CheckFramebufferStatus(FramebufferTarget.Framebuffer);
            if (status != FramebufferErrorCode.FramebufferComplete)
                throw new InvalidOperationException($"the window has no stencil buffer and a framebuffer object with one is {status}");
            (width, height) = (w, h);
        }
        GL.BindFramebuffer(FramebufferTarget.Framebuffer, framebuffer);
    }

    public void Delete()
    {
        if (framebuffer == 0) return;
        GL.DeleteFramebuffer(framebuffer);
        GL.DeleteRenderbuffer(color);
        GL.DeleteRenderbuffer(depth);
        framebuffer = color = depth = 0;
    }
}
