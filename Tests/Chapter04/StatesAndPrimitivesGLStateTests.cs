using GameHosting;
using OpenTK.Graphics.OpenGL;

namespace Tests.Chapter04;

/// <summary>1.4: every scene of the section hands GL back with no error and polygon mode Fill, whatever mode it drew in.</summary>
public sealed class StatesAndPrimitivesGLStateTests
{
    [Test]
    public void EveryOneFourSceneLeavesNoErrorAndRestoresFill()
    {
        foreach (var scene in GameApplication.SceneCatalog.All.Where(s => s.Chapter == "1.4"))
        {
            using var context = new OffscreenContext(64, 64);
            var driver = new SceneDriver(scene.Create());
            driver.Start(64, 64);
            driver.Render();
            Assert.That(GL.GetError(), Is.EqualTo(ErrorCode.NoError), scene.Id);
            var modes = new int[2];
            GL.GetInteger(GetPName.PolygonMode, modes);
            Assert.That(modes, Is.EqualTo(new[] { (int)PolygonMode.Fill, (int)PolygonMode.Fill }), $"{scene.Id} leaves polygon mode Fill");
            driver.Stop();
        }
    }
}
