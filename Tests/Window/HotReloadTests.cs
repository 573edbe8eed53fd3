using GameApplication;
using GameApplication.WindowExtras;
using GameFramework;
using GameFramework.Imaging;
using GameHosting;
using GameHosting.Imaging;
using OpenTK.Graphics.OpenGL;
using Tests.Support;

namespace Tests.Window;

/// <summary>
/// Hot reload without <c>dotnet watch</c>: the runtime's call of the update handler is made here, off the window's
/// thread as the hot reload agent makes it, and the window's next frame must be the offscreen frame of the scene at
/// the same frame number, with the code as it is after the edit. The restart that a rude edit causes comes back to
/// the scene and frame the window saved.
/// </summary>
[NonParallelizable] // a window in this process, with the process's one texture manager (see TimelineTests)
public class HotReloadTests
{
    /// <summary>
    /// A scene whose code a test "edits": <see cref="Edited"/> stands for the new method bodies the runtime swaps in.
    /// Update turns a triangle (30 or 90 degrees a second) and Render draws it (green or red), so an edited Render
    /// shows without a replay but an edited Update only from one.
    /// </summary>
    sealed class EditableScene : Game
    {
        public static bool Edited;
        float angle;

        public override void Update(float dTime) => angle += (Edited ? 90f : 30f) * dTime;

        public override void Render()
        {
            GL.Begin(PrimitiveType.Triangles);
            GL.Color3(Edited ? 1f : 0.2f, Edited ? 0.2f : 1f, 0.2f);
            for (int i = 0; i < 3; i++)
            {
                float a = (angle + i * 120f) * MathF.PI / 180f;
                GL.Vertex2(0.8f * MathF.Cos(a), 0.8f * MathF.Sin(a));
            }
            GL.End();
        }
    }

    static readonly SceneInfo Editable = new("hot-reload-editable", "1.3.4", "test", "a scene a test edits",
        () => new EditableScene(), [0], "an edited Update and Render");

    [SetUp]
    public void NotEdited() => EditableScene.Edited = false;

    [TearDown]
    public void Unedit() => EditableScene.Edited = false;

    static MainGameWindow OpenWindow(SceneInfo scene) => TestWindow.OpenLikeOffscreen(scene);

    /// <summary>Real time of <paramref name="frames"/> 1/60 s ticks: the scene runs, not paused.</summary>
    static void Run(MainGameWindow window, int frames)
    {
        for (int i = 0; i < frames; i++) window.Tick(1 / 60.0);
        Assert.That(window.Loop!.Frame, Is.EqualTo(frames), "one step per 1/60 s tick");
    }

    /// <summary>The edit as the hot reload agent reports it: on a thread of its own.</summary>
    static void ApplyEdit() => Task.Run(() =>
    {
        HotReloadHandler.ClearCache(null);
        HotReloadHandler.UpdateApplication([typeof(EditableScene)]);
    }).Wait();

    static RgbaImage Shown(MainGameWindow window)
    {
        window.RenderGame();
        GLCheck.ThrowIfError("rendering the window's frame");
        var shown = FrameCapture.Read(window.ClientSize.Width, window.ClientSize.Height);
        window.DrawOverlay();
        window.SwapBuffers();
        return shown;
    }

    static string Offscreen(string name, RgbaImage image)
    {
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"hotreload-offscreen-{name}.png");
        PngWriter.Write(path, image);
        return path;
    }

    [Test]
    public void AnAppliedEditReplaysARunningSceneToItsFrame()
    {
        const string sceneId = "mr-roboto";
        const int frame = 40;
        var scene = SceneCatalog.Find(sceneId);
        string expected = Offscreen($"{sceneId}-{frame}", TestRender.Frame(sceneId, frame, MainGameWindow.DefaultWidth, MainGameWindow.DefaultHeight));
        using var window = OpenWindow(scene);
        try
        {
            Run(window, frame);
            var before = window.Loop;
            ApplyEdit();
            Assert.That(window.Loop, Is.SameAs(before), "nothing happens on the agent's thread");
            window.Tick(0);
            Assert.That(window.Loop, Is.Not.SameAs(before), "the window's tick re-created the scene");
            Assert.That((window.Loop!.Frame, window.Loop.Paused), Is.EqualTo((frame, false)), "at the same frame, still running");
            GoldenComparer.AssertMatches($"hotreload-{sceneId}", frame, Shown(window), expected);
            window.Tick(1 / 60.0);
            Assert.That(window.Loop.Frame, Is.EqualTo(frame + 1), "and it runs on from there");
        }
        finally
        {
            window.StopScene();
        }
    }

    [Test]
    public void AnEditedUpdateShowsFromTheReplayAndAnEditedRenderAtOnce()
    {
        const int frame = 50;
        var unedited = TestRender.Frame(Editable.Create, frame, MainGameWindow.DefaultWidth, MainGameWindow.DefaultHeight);
        EditableScene.Edited = true;
        var edited = TestRender.Frame(Editable.Create, frame, MainGameWindow.DefaultWidth, MainGameWindow.DefaultHeight);
        EditableScene.Edited = false;
        Assert.That(Visible.Difference(unedited, edited).Share, Is.GreaterThan(0.5), "the edit changes the picture");
        string uneditedPath = Offscreen("editable-unedited", unedited), editedPath = Offscreen("editable-edited", edited);

        using var window = OpenWindow(Editable);
        try
        {
            Run(window, frame);
            GoldenComparer.AssertMatches("hotreload-before-the-edit", frame, Shown(window), uneditedPath);

            // The runtime swapped the method bodies: the next Render is the new one, over the state the old Update left.
            EditableScene.Edited = true;
            var renderOnly = Shown(window);
            Assert.That(Visible.Difference(renderOnly, unedited).Share, Is.GreaterThan(0.5), "the edited Render shows at once");
            Assert.That(Visible.Difference(renderOnly, edited).Share, Is.GreaterThan(0.05),
                "without the replay the triangle still stands where the old Update turned it");

            ApplyEdit();
            window.Tick(0);
            Assert.That(window.Loop!.Frame, Is.EqualTo(frame));
            GoldenComparer.AssertMatches("hotreload-after-the-edit", frame, Shown(window), editedPath);
        }
        finally
        {
            window.StopScene();
        }
    }

    [Test]
    public void ARestartComesBackToTheSavedSceneAndFrame()
    {
        const string sceneId = "mr-roboto";
        const int frame = 42;
        string expected = Offscreen($"{sceneId}-{frame}-resumed", TestRender.Frame(sceneId, frame, MainGameWindow.DefaultWidth, MainGameWindow.DefaultHeight));
        string state = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"hotreload-state-{Environment.ProcessId}.txt");
        File.Delete(state);
        using var window = OpenWindow(SceneCatalog.Find(sceneId));
        try
        {
            window.HotReload.StatePath = state;
            Assert.That(window.HotReload.Resume(), Is.False, "nothing saved yet");
            window.Timeline.JumpTo(frame);
            window.HotReload.Tick();
            Assert.That(File.ReadAllText(state), Is.EqualTo($"{sceneId} {frame} paused"));

            // The restarted program opens on the scene of its arguments (here the first one), then resumes.
            window.StopScene();
            window.Navigator.MoveTo(0);
            window.StartScene();
            Assert.That(window.HotReload.Resume(), Is.True);
            Assert.That((window.Navigator.Scene.Id, window.Loop!.Frame, window.Loop.Paused), Is.EqualTo((sceneId, frame, true)));
            GoldenComparer.AssertMatches($"hotreload-resumed-{sceneId}", frame, Shown(window), expected);

            File.WriteAllText(state, "no-such-scene 12 paused");
            Assert.That(window.HotReload.Resume(), Is.False, "a scene that is not in the catalogue is skipped");
            File.WriteAllText(state, $"{sceneId} twelve paused");
            Assert.That(window.HotReload.Resume(), Is.False, "a line that is not scene, frame, state is skipped");
        }
        finally
        {
            window.StopScene();
            File.Delete(state);
        }
    }
}
