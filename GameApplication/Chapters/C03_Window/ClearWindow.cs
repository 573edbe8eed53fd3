using System.Drawing;
using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C03_Window;

/// <summary>
/// 1.3.2 Using callbacks: "the first two lines of OpenGL". Render sets the clear colour to CadetBlue and
/// clears the colour and depth buffers; the game draws nothing yet ("TODO: Render your game here"), and the
/// window swaps buffers after Render. From 1.3.4 on the window does this clear before every game's Render,
/// so later scenes do not repeat it.
/// </summary>
public sealed class ClearWindow : Game
{
    public override void Render()
    {
        GL.ClearColor(Color.CadetBlue);
        GL.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
        // TODO: Render your game here
    }
}
