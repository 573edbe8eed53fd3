using System.Drawing;
using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameHosting;

/// <summary>
/// What both hosts do with a scene (book 1.3.4, "static reference"): Initialize, then Resize with the viewport
/// set, Update with buffered input, Render after the window's CadetBlue clear (the clear 1.3.2 teaches, which
/// 1.3.4's window does before every game's Render), Shutdown. Both hosts update it through
/// <see cref="FixedStepLoop"/>, in steps of <see cref="FixedTimestep"/>.
/// </summary>
public sealed class SceneDriver(Game game)
{
    public const float FixedTimestep = 1f / 60f;

    public Game Game { get; } = game;
    public InputManager Input { get; } = new();

    /// <summary>How many times <see cref="Update"/> has run: the number of the next rendered frame.</summary>
    public int Updates { get; private set; }

    public void Start(int width, int height)
    {
        // Whatever a scene enables it leaves behind at Stop; the next scene starts from GL's defaults.
        GL.PushAttrib(AttribMask.AllAttribBits);
        GL.PushClientAttrib(ClientAttribMask.ClientAllAttribBits);
        ResetMatrices();
        Game.Input = Input;
        Game.Initialize();
        Resize(width, height);
    }

    public void Resize(int width, int height)
    {
        GL.Viewport(0, 0, width, height);
        Game.Resize(width, height);
    }

    public void Update(float dTime, InputFrame input)
    {
        Input.Update(input);
        Game.Update(dTime);
        Updates++;
    }

    public void Render()
    {
        GL.ClearColor(Color.CadetBlue);
        GL.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
        Game.Render();
    }

    public void Stop()
    {
        Game.Shutdown();
        ResetMatrices();
        GL.PopClientAttrib();
        GL.PopAttrib();
    }

    static void ResetMatrices()
    {
        foreach (var mode in new[] { MatrixMode.Texture, MatrixMode.Projection, MatrixMode.Modelview })
        {
            GL.MatrixMode(mode);
            GL.LoadIdentity();
        }
    }
}
