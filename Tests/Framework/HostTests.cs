using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;
using Tests.Support;

namespace Tests.Framework;

public class HostTests
{
    sealed class Recorder : Game
    {
        public readonly List<string> Calls = [];
        public int Updates;
        public float Time;
        public override void Initialize() => Calls.Add("Initialize");
        public override void Resize(int width, int height) { base.Resize(width, height); Calls.Add($"Resize {width}x{height}"); }
        public override void Update(float dTime) { Updates++; Time += dTime; }
        public override void Render() => Calls.Add($"Render after {Updates}");
        public override void Shutdown() => Calls.Add("Shutdown");
    }

    [Test]
    public void FrameNIsTheRenderAfterNUpdates()
    {
        var game = new Recorder();
        OffscreenHost.Render(() => game, [0, 3, 10], 16, 16);
        Assert.Multiple(() =>
        {
            Assert.That(game.Calls, Is.EqualTo(new[] { "Initialize", "Resize 16x16", "Render after 0", "Render after 3", "Render after 10", "Shutdown" }));
            Assert.That(game.Time, Is.EqualTo(10 / 60f).Within(1e-6));
        });
    }

    [Test]
    public void EveryFrameRendersAfterEachUpdateAsTheWindowDoes()
    {
        var game = new Recorder();
        OffscreenHost.Render(() => game, [0, 3], 16, 16, everyFrame: true);
        Assert.Multiple(() =>
        {
            Assert.That(game.Calls, Is.EqualTo(new[] { "Initialize", "Resize 16x16", "Render after 0", "Render after 1", "Render after 2", "Render after 3", "Shutdown" }));
            Assert.That(game.Time, Is.EqualTo(3 / 60f).Within(1e-6));
        });
    }

    [Test]
    public void OnlyTheWantedFramesAreReadBack()
    {
        var game = new Recorder();
        var frames = OffscreenHost.Render(() => game, [10, 0, 10], 16, 16);
        Assert.Multiple(() =>
        {
            Assert.That(frames.Select(f => f.Frame), Is.EqualTo(new[] { 0, 10 }));
            Assert.That(game.Time, Is.EqualTo(10 / 60f).Within(1e-6));
        });
    }

    sealed class Broken : Game
    {
        public override void Render() => GL.Begin(PrimitiveType.Points + 1000); // an invalid enum
    }

    [Test]
    public void AGLErrorInAFrameFailsTheRun() =>
        Assert.That(() => OffscreenHost.RenderFrame(() => new Broken(), 0, 8, 8),
            Throws.TypeOf<GLErrorException>().With.Message.Contains("InvalidEnum").And.Message.Contains("frame 0"));

    sealed class Leaky : Game
    {
        public override void Initialize() { GL.Enable(EnableCap.CullFace); GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Line); }
    }

    [Test]
    public void DriverRestoresStateBetweenScenesInOneContext()
    {
        using var context = new OffscreenContext(8, 8);
        var driver = new SceneDriver(new Leaky());
        driver.Start(8, 8);
        driver.Stop();
        var mode = new int[2];
        GL.GetInteger(GetPName.PolygonMode, mode);
        Assert.Multiple(() =>
        {
            Assert.That(GL.IsEnabled(EnableCap.CullFace), Is.False);
            Assert.That((PolygonMode)mode[0], Is.EqualTo(PolygonMode.Fill));
        });
        GLCheck.ThrowIfError("driver start/stop");
    }

    [Test]
    public void ClearIsCadetBlue()
    {
        var image = TestRender.Frame("clear-window", 0, 32, 24);
        for (int y = 0; y < 24; y += 7) for (int x = 0; x < 32; x += 5) Pixels.AssertColor(image, x, y, Pixels.CadetBlue, 0);
    }

    [Test]
    public void ContextHasDepthStencilAndReadsBackTopRowFirst()
    {
        using var context = new OffscreenContext(4, 4);
        Assert.Multiple(() =>
        {
            Assert.That(GL.GetInteger(GetPName.DepthBits), Is.GreaterThanOrEqualTo(24));
            Assert.That(GL.GetInteger(GetPName.StencilBits), Is.GreaterThanOrEqualTo(8));
        });
        GL.ClearColor(0, 0, 0, 1);
        GL.Clear(ClearBufferMask.ColorBufferBit);
        GL.Enable(EnableCap.ScissorTest);
        GL.Scissor(0, 3, 4, 1); // GL's top row (y counts up)
        GL.ClearColor(1, 0, 0, 1);
        GL.Clear(ClearBufferMask.ColorBufferBit);
        GL.Disable(EnableCap.ScissorTest);
        RgbaImage image = context.ReadPixels();
        Assert.Multiple(() =>
        {
            Assert.That(image[0, 0].R, Is.EqualTo(255), "row 0 of the image is the top of the screen");
            Assert.That(image[0, 3].R, Is.EqualTo(0));
        });
    }

    /// <summary>A frame read straight into the image and flipped in place is the frame read into an array and
    /// copied bottom row last, for an odd height (a middle row that stays) and an even one, with and without alpha.</summary>
    [TestCase(5, 7), TestCase(6, 4), TestCase(1, 1)]
    public void ReadIntoFlipsInPlaceAsACopyWould(int width, int height)
    {
        using var context = new OffscreenContext(width, height);
        GL.Enable(EnableCap.ScissorTest);
        for (int y = 0; y < height; y++)
        {
            GL.Scissor(0, y, width, 1);
            GL.ClearColor(y / (float)height, 1 - y / (float)height, 0.5f, y % 2 == 0 ? 0.25f : 0.75f);
            GL.Clear(ClearBufferMask.ColorBufferBit);
        }
        GL.Disable(EnableCap.ScissorTest);
        GL.PixelStore(PixelStoreParameter.PackAlignment, 1);
        var bottomUp = new byte[width * height * 4];
        GL.ReadPixels(0, 0, width, height, PixelFormat.Rgba, PixelType.UnsignedByte, bottomUp);
        var expected = RgbaImage.FromBottomUp(width, height, bottomUp);

        var image = new RgbaImage(width, height);
        FrameCapture.ReadInto(image, keepAlpha: true);
        Assert.That(image.SameAs(expected), Is.True, "keeping alpha");
        FrameCapture.ReadInto(image);
        for (int i = 3; i < expected.Pixels.Length; i += 4) expected.Pixels[i] = 255;
        Assert.That(image.SameAs(expected), Is.True, "opaque");
    }

    /// <summary>RenderEach hands over every wanted frame, in order, in one buffer (nothing per frame), with the
    /// pixels Render's copies have.</summary>
    [Test]
    public void RenderEachStreamsTheFramesRenderKeeps()
    {
        var scene = GameApplication.SceneCatalog.Find("motion-blur");
        int[] frames = [0, 2, 5];
        var kept = OffscreenHost.Render(scene.Create, frames, 64, 48, scene.Script, scene.EveryFrame);
        var seen = new List<int>();
        var buffers = new HashSet<byte[]>(ReferenceEqualityComparer.Instance);
        OffscreenHost.RenderEach(scene.Create, frames, 64, 48, (frame, image) =>
        {
            Assert.That(image.SameAs(kept[seen.Count].Image), Is.True, $"frame {frame}");
            seen.Add(frame);
            buffers.Add(image.Pixels);
        }, scene.Script, scene.EveryFrame);
        Assert.Multiple(() =>
        {
            Assert.That(seen, Is.EqualTo(frames));
            Assert.That(buffers, Has.Count.EqualTo(1));
            Assert.That(kept.Select(k => k.Image.Pixels).Distinct().Count(), Is.EqualTo(3), "Render's frames are copies of their own");
            Assert.That(kept[0].Image.SameAs(kept[2].Image), Is.False, "the scene moves, so the frames tell each other apart");
        });
    }

    // Goldens already show that renders repeat across processes; this runs every scene twice in-process, to frame 3
    // whatever its goldens: at frame 0 "alone" and "after every frame" are the same single render and prove nothing
    // of state left behind. State a Render leaves shows from the second render on, and time or randomness from
    // outside Update in any frame after the first, so three updates are enough.
    const int ShortRun = 3;

    static IEnumerable<TestCaseData> Scenes() =>
        GameApplication.SceneCatalog.All.Select(s => new TestCaseData(s.Id).SetName($"{{m}}({s.Id})"));

    /// <summary>
    /// The window renders after every update; goldens render only their frame. The two must be byte-identical:
    /// a difference means the scene is not deterministic (time or randomness from outside Update and a seeded
    /// Random) or its frames leave something behind for the next one (GL state, or state changed in Render).
    /// One loop over the catalogue proves both.
    /// </summary>
    [TestCaseSource(nameof(Scenes))]
    public void RendersTheSameAloneAndAfterEveryFrame(string sceneId)
    {
        var scene = GameApplication.SceneCatalog.Find(sceneId);
        const int frame = ShortRun;
        // A scene whose lesson is state left behind by the previous Render (EveryFrame) is rendered after every
        // frame by every host, so both renders are; what is left to check for it is determinism.
        var alone = TestRender.Frame(sceneId, frame); // the render probe tests of this frame read too
        var afterEveryFrame = OffscreenHost.Render(scene.Create, [frame], TestRender.Width, TestRender.Height, scene.Script, everyFrame: true)[0].Image;
        Assert.That(afterEveryFrame.SameAs(alone), Is.True,
            $"{sceneId} frame {frame} rendered alone differs from the same frame after rendering every frame: " +
            $"{GameHosting.Imaging.ImageDiff.Compare(alone, afterEveryFrame).Describe()}");
    }
}
