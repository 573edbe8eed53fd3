using GameFramework;
using GameApplication.Grading;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;
using GameApplication;

namespace Tests.Tools;

/// <summary>
/// A test-only exercise ("light a quad with a point light left of centre") and students' attempts at it:
/// right, untouched, wrong, throwing, GL-erroring and hanging.
/// </summary>
public static class ExerciseTestScenes
{
    public const string Id = "tools-test-light";

    /// <summary>Light x of the reference; the wrong attempt puts it at +<see cref="LightX"/>.</summary>
    public const float LightX = -0.5f;

    public static readonly SceneInfo Exercise = new(Id, "9.9.1", "Test lighting", "A point light left of centre",
        () => new LitQuad(LightX), [0, 5],
        "Exercise: light a 20x20-tessellated quad filling the screen with a white point light at (-0.5, 0, 0.5).",
        IsExercise: true);

    /// <summary>The reference: a screen-filling quad, tessellated so per-vertex lighting shows the light's place.</summary>
    public class LitQuad(float lightX) : Game
    {
        public override void Render()
        {
            GL.Enable(EnableCap.Lighting);
            GL.Enable(EnableCap.Light0);
            GL.Light(LightName.Light0, LightParameter.Position, new[] { lightX, 0f, 0.5f, 1f });
            GL.Light(LightName.Light0, LightParameter.Diffuse, new[] { 1f, 1f, 1f, 1f });
            GL.Light(LightName.Light0, LightParameter.QuadraticAttenuation, 1.5f);
            const int n = 20;
            GL.Normal3(0f, 0f, 1f);
            GL.Begin(PrimitiveType.Quads);
            for (int i = 0; i < n; i++)
                for (int j = 0; j < n; j++)
                {
                    float x0 = -1 + 2f * i / n, x1 = -1 + 2f * (i + 1) / n, y0 = -1 + 2f * j / n, y1 = -1 + 2f * (j + 1) / n;
                    GL.Vertex3(x0, y0, 0f); GL.Vertex3(x1, y0, 0f); GL.Vertex3(x1, y1, 0f); GL.Vertex3(x0, y1, 0f);
                }
            GL.End();
        }
    }

    /// <summary>
    /// A student's correct answer (found through its attribute), written from the prompt rather than from the
    /// reference: its own loops and arrays, the same 20x20 quads and the same light.
    /// </summary>
    [Exercise(Id)]
    public sealed class StudentAnswer : Game
    {
        public override void Render() => StudentQuad(-0.5f);
    }

    /// <summary>The light on the wrong side: the same student's code with x = +0.5.</summary>
    public sealed class WrongLight : Game
    {
        public override void Render() => StudentQuad(0.5f);
    }

    static void StudentQuad(float lightX)
    {
        float[] position = [lightX, 0f, 0.5f, 1f], white = [1f, 1f, 1f, 1f];
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Position, position);
        GL.Light(LightName.Light0, LightParameter.Diffuse, white);
        GL.Light(LightName.Light0, LightParameter.QuadraticAttenuation, 1.5f);
        GL.Normal3(0f, 0f, 1f);
        GL.Begin(PrimitiveType.Quads);
        const float step = 0.1f;
        for (int column = 0; column < 20; column++)
        {
            float left = column * step - 1, right = (column + 1) * step - 1;
            for (int row = 0; row < 20; row++)
            {
                float bottom = row * step - 1, top = (row + 1) * step - 1;
                GL.Vertex2(left, bottom); GL.Vertex2(right, bottom); GL.Vertex2(right, top); GL.Vertex2(left, top);
            }
        }
        GL.End();
    }

    /// <summary>The starter as handed out: draws nothing.</summary>
    public sealed class UntouchedStarter : Game;

    public sealed class Throwing : Game
    {
        public override void Update(float dTime) => throw new InvalidOperationException("student bug in Update");
    }

    public sealed class LeavesGLError : Game
    {
        public override void Render() => GL.MatrixMode((MatrixMode)0x1234); // not a matrix mode: InvalidEnum
    }

    /// <summary>Hangs in Render until the test lets it go (blocked, not spinning, so it costs no CPU).</summary>
    public sealed class Hanging : Game
    {
        public static readonly ManualResetEventSlim Release = new(false);
        public override void Render() => Release.Wait();
    }

    static readonly Lazy<ExerciseChecker.RenderOutcome> Reference = new(() => Render(Exercise.Create));

    /// <summary>Renders one of these test scenes (our code, so on a thread here) at the exercise's frames.</summary>
    public static ExerciseChecker.RenderOutcome Render(Func<Game> create) =>
        ExerciseChecker.RenderOnOwnThread(create, Exercise.GoldenFrames, Exercise.Script, IsolationLimits.DefaultTimeout);

    /// <summary>The verdict on <typeparamref name="T"/> against the reference.</summary>
    public static ExerciseResult Check<T>() where T : Game, new() => Check(typeof(T).Name, () => new T());

    public static ExerciseResult Check(string name, Func<Game> create) => ExerciseChecker.Judge(Exercise, name, Reference.Value, Render(create));
}

/// <summary>Classes for the discovery tests: each id marks one case.</summary>
public static class DiscoveryCases
{
    [Exercise("tools-test-twice")] public sealed class First : Game;
    [Exercise("tools-test-twice")] public sealed class Second : Game;
    [Exercise("tools-test-not-a-game")] public sealed class NotAGame;
    [Exercise("tools-test-no-constructor")] public sealed class NeedsArgument(int value) : Game { public int Value => value; }
    [Exercise("tools-test-abstract")] public abstract class Abstract : Game;
}
