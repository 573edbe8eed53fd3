using GameApplication.Chapters.C07_BlendingAndFog;
using GameFramework;
using OpenTK.Graphics.OpenGL;
using Tests.Support;

namespace Tests.Chapter07;

/// <summary>
/// 1.7.2 fog against its formulas: an unlit white wall filling the view at a known eye distance must be
/// f·white + (1 − f)·CadetBlue, with f from <see cref="FogScene.FogFactor"/>; and the distance is measured
/// from the eye, not from the near plane (the book's claim).
/// </summary>
[TestOf(typeof(FogScene))]
public sealed class FogSceneTests
{
    sealed class FoggedWall(FogMode mode, float distance, float near) : Game
    {
        public override void Initialize() => FogScene.SetFog(mode);

        public override void Resize(int width, int height)
        {
            base.Resize(width, height);
            GL.MatrixMode(MatrixMode.Projection);
            GL.LoadIdentity();
            GL.Ortho(-1, 1, -1, 1, near, 1000);
            GL.MatrixMode(MatrixMode.Modelview);
        }

        public override void Render()
        {
            GL.Color3(1f, 1f, 1f);
            GL.Begin(PrimitiveType.Quads);
            GL.Vertex3(-1f, -1f, -distance);
            GL.Vertex3(1f, -1f, -distance);
            GL.Vertex3(1f, 1f, -distance);
            GL.Vertex3(-1f, 1f, -distance);
            GL.End();
        }
    }

    static (int, int, int) Expected(float f) =>
        ((int)Math.Round(f * 255 + (1 - f) * 95), (int)Math.Round(f * 255 + (1 - f) * 158), (int)Math.Round(f * 255 + (1 - f) * 160));

    [TestCase(FogMode.Linear, 20f)]
    [TestCase(FogMode.Linear, 8f)]
    [TestCase(FogMode.Exp, 10f)]
    [TestCase(FogMode.Exp, 30f)]
    [TestCase(FogMode.Exp2, 10f)]
    [TestCase(FogMode.Exp2, 25f)]
    public void WallColourFollowsTheFogFormula(FogMode mode, float distance)
    {
        var image = TestRender.Frame(() => new FoggedWall(mode, distance, 0.1f), 0, 16, 16);
        float f = FogScene.FogFactor(mode, distance);
        Assert.That(f, Is.InRange(0.05f, 0.95f), "a distance where the fog is partial");
        Pixels.AssertColor(image, 8, 8, Expected(f), 2, $"{mode} at {distance}, f = {f}");
    }

    [Test]
    public void LinearFormulaValues()
    {
        Assert.That(FogScene.FogFactor(FogMode.Linear, FogScene.LinearStart), Is.EqualTo(1f));
        Assert.That(FogScene.FogFactor(FogMode.Linear, FogScene.LinearEnd), Is.EqualTo(0f));
        Assert.That(FogScene.FogFactor(FogMode.Linear, 20f), Is.EqualTo(0.5f));
        Assert.That(FogScene.FogFactor(FogMode.Linear, 100f), Is.EqualTo(0f), "clamped");
    }

    [Test]
    public void FogDistanceIsFromTheEyeNotTheNearPlane()
    {
        var nearPlaneClose = TestRender.Frame(() => new FoggedWall(FogMode.Linear, 20f, 0.1f), 0, 16, 16);
        var nearPlaneFar = TestRender.Frame(() => new FoggedWall(FogMode.Linear, 20f, 10f), 0, 16, 16);
        Assert.That(nearPlaneFar[8, 8], Is.EqualTo(nearPlaneClose[8, 8]));
    }

    [Test]
    public void FurtherCubesAreFoggier()
    {
        // The nearest and the furthest cube of the linear scene: the far one is (almost) the fog colour.
        var image = TestRender.Frame("fog-linear", 0);
        var view = Math_Implementation.Matrix4.LookAt(FogScene.Eye, new Math_Implementation.Vector3(0, 0, -20), new Math_Implementation.Vector3(0, 1, 0));
        var centers = FogScene.CubeCenters().ToList();
        var near = Chapter08.Projector.ToPixelIndex(centers[0], view);
        var far = Chapter08.Projector.ToPixelIndex(centers[^1], view);
        var n = image[near.X, near.Y];
        Assert.That(n.R, Is.GreaterThan(n.G + 80), $"near cube is clearly red: {n}");
        float farDistance = Math_Implementation.Vector3.Distance(FogScene.Eye, centers[^1]);
        Assert.That(FogScene.FogFactor(FogMode.Linear, farDistance), Is.Zero, "the last cube is past the fog end");
        Pixels.AssertColor(image, far.X, far.Y, Pixels.CadetBlue, 2, "the furthest cube is hidden in fog");
    }
}
