using GameApplication.Overlay;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using OpenTK.Input;

namespace GameApplication.WindowExtras;

/// <summary>
/// <c>window ID --frames N --screenshot FILE</c>: runs the window's scene for N fixed 1/60 s steps the way a
/// student steps it — paused from the start, then one `.` per frame through the same key handling and loop as
/// the keyboard, with real time passing in between (which a paused scene must ignore) — and returns the last
/// frame as the scene drew it, which the window tests hold equal to the offscreen frame of that number.
/// </summary>
internal static class ScriptedFrames
{
    public static RgbaImage Run(MainGameWindow window, int frames, InputScript? script, CompareView view)
    {
        window.Script = script ?? window.Navigator.Scene.Script ?? InputScript.None;
        window.ThrowGLErrors = true; // every GL error is a failure, not a console line
        if (window.Comparison != null) window.Comparison.View = view;
        else if (view != CompareView.Student) throw new UserError("--view needs an exercise with --assembly or --student");
        window.Visible = true;
        window.ProcessEvents();
        window.StartScene();
        GLCheck.ThrowIfError("Initialize and Resize");
        PressHostKey(window, Key.F3);
        RgbaImage? last = null;
        int w = window.ClientSize.Width, h = window.ClientSize.Height;
        // Frame 0 is the render before any update, as in the offscreen host.
        for (int i = 0; i <= frames; i++)
        {
            window.ProcessEvents();
            if (i > 0) PressHostKey(window, Key.Period);
            if (window.Loop!.Frame != i) throw new InvalidOperationException($"the window is at frame {window.Loop.Frame} after {i} steps");
            window.RenderGame();
            GLCheck.ThrowIfError($"rendering frame {i}");
            if (i == frames) last = FrameCapture.Read(w, h);
            // The paused status line is drawn over every frame but the captured one comes first: the next
            // frame's equality with the offscreen host shows the overlay left no state behind.
            window.DrawOverlay();
            GLCheck.ThrowIfError($"the overlay over frame {i}");
            window.SwapBuffers();
        }
        window.StopScene();
        window.Script = null;
        return last!;
    }

    /// <summary>A tap of <paramref name="key"/> as the keyboard would deliver it, then a tick with a quarter second of real time.</summary>
    static void PressHostKey(MainGameWindow window, Key key)
    {
        window.Input.Press(key);
        window.Tick(0.25);
        window.Input.Release(key);
        window.Tick(0.25);
    }
}
