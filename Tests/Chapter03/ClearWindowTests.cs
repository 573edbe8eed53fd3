using GameApplication.Chapters.C03_Window;
using GameFramework;
using OpenTK.Graphics.OpenGL;
using Tests.Support;

namespace Tests.Chapter03;

/// <summary>1.3.2: the scene's own Render sets the clear colour and clears.</summary>
[TestOf(typeof(ClearWindow))]
public sealed class ClearWindowTests
{
    /// <summary>Paints the frame black first, so only the scene's own clear can make it CadetBlue.</summary>
    sealed class BlackFirst(Game scene) : Game
    {
        public override void Render()
        {
            GL.ClearColor(0f, 0f, 0f, 1f);
            GL.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
            scene.Render();
        }
    }

    [Test]
    public void RenderClearsToCadetBlueItself()
    {
        var image = TestRender.Frame(() => new BlackFirst(new ClearWindow()), 0, 16, 12);
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
            {
                var (r, g, b, _) = image[x, y];
                Assert.That((r, g, b), Is.EqualTo(Pixels.CadetBlue), $"pixel ({x}, {y}): ClearWindow.Render must clear to CadetBlue (95,158,160)");
            }
    }
}
