using GameApplication.Chapters.C11_AdvancedTopics;
using GameHosting;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter11;

/// <summary>1.11.8: the shadow is where the shadow matrix puts it, half as bright as the floor beside it, and
/// (with the stencil) nowhere off the floor.</summary>
[TestOf(typeof(PlanarShadows))]
public sealed class PlanarShadowsTests
{
    static float Seconds(int frame) => frame * SceneDriver.FixedTimestep;

    static Vector3[] ShadowOfHead(int frame)
    {
        var light = new Vector4(PlanarShadows.LightAt(Seconds(frame)), 1);
        return ShadowsGeometry.Head.Vertices.Select(v => ShadowMatrix.ShadowOf(ShadowStage.FloorPlane, light, v)).ToArray();
    }

    [TestCase(240)]
    [TestCase(150)]
    [TestCase(200)]
    public void TheFloorIsHalfAsBrightWhereTheShadowMatrixProjectsTheHead(int frame)
    {
        var image = TestRender.Frame("planar-shadows", frame);
        var shadow = ShadowOfHead(frame);
        var light = PlanarShadows.LightAt(Seconds(frame));
        Vector3 centre = ShadowMatrix.ShadowOf(ShadowStage.FloorPlane, new Vector4(light, 1), ShadowStage.HeadPosition);
        // Beside the shadow: the nearest lit floor in view (rings round the centre), clear of the shadow's edge, so
        // about as far from the light as the shadow's centre.
        var across = Vector3.Normalize(Vector3.Cross(new Vector3(light.X, 0, light.Z), Vector3.UnitY));
        bool LitFloor(Vector3 c) => MathF.Abs(c.X) < 2.8f && MathF.Abs(c.Z) < 2.8f && !ShadowsGeometry.Blocked(ShadowStage.HighEye, c)
            && new[] { 0f, 0.15f, -0.15f }.All(e => !ShadowsGeometry.Blocked(c + across * e, light));
        Vector3 beside = Enumerable.Range(1, 40).SelectMany(i => Enumerable.Range(0, 24).Select(k =>
                centre + new Vector3(MathF.Cos(k * MathF.PI / 12), 0, MathF.Sin(k * MathF.PI / 12)) * (0.1f * i)))
            .FirstOrDefault(LitFloor, centre);

        var inShadow = ShadowsGeometry.ToPixel(centre, ShadowStage.HighEye, ShadowStage.HighTarget);
        var lit = ShadowsGeometry.ToPixel(beside, ShadowStage.HighEye, ShadowStage.HighTarget);
        Assert.That(ShadowsGeometry.IsGrey(image, inShadow) && ShadowsGeometry.IsGrey(image, lit), Is.True,
            $"both probes are on the grey floor: {image[inShadow.X, inShadow.Y]} at {inShadow}, {image[lit.X, lit.Y]} at {lit}");
        float ratio = ShadowsGeometry.Brightest(image, inShadow) / (float)ShadowsGeometry.Brightest(image, lit);
        Assert.That(ratio, Is.InRange(0.4f, 0.62f),
            $"frame {frame}: the head's shadow centre {centre} (pixel {inShadow}) is 50% black over the floor beside it {beside} (pixel {lit})");
    }

    /// <summary>Frame 150: the light is low behind the head and the flattened head reaches past the floor's front
    /// edge. Those pixels show the sky with the stencil test and a shadow hanging in the air without it.</summary>
    [Test]
    public void NoShadowOffTheFloorWithTheStencilAndSomeWithout()
    {
        var off = ShadowOfHead(150)
            .Where(v => MathF.Max(MathF.Abs(v.X), MathF.Abs(v.Z)) > ShadowStage.FloorHalfSize + 0.15f)
            .Select(v => ShadowsGeometry.ToPixel(v, ShadowStage.HighEye, ShadowStage.HighTarget))
            .Where(p => p.X >= 0 && p.Y >= 0 && p.X < TestRender.Width && p.Y < TestRender.Height)
            .Distinct().ToList();
        Assert.That(off, Has.Count.GreaterThan(20), "part of the head's shadow falls past the floor's edge at frame 150");

        var stencilled = TestRender.Frame("planar-shadows", 150);
        var unstencilled = TestRender.Frame("planar-shadows-unstencilled", 150);
        Assert.Multiple(() =>
        {
            foreach (var p in off) Pixels.AssertColor(stencilled, p.X, p.Y, Pixels.CadetBlue, 0, "off the floor, with the stencil");
            // Vertices on the flattened outline may fall just outside the rasterised triangles: most, not all.
            int dark = off.Count(p => ShadowsGeometry.Brightest(unstencilled, p) < 130);
            Assert.That(dark, Is.GreaterThan(off.Count * 3 / 4), "without the stencil the flattened head darkens the sky at the probes");
        });
    }

    /// <summary>The light is on screen in every golden frame, its marker where our projection puts it, and the
    /// shadow lies beyond the head on the far side from it.</summary>
    [TestCase(0)]
    [TestCase(60)]
    [TestCase(150)]
    public void TheLightIsOnScreenAndTheShadowFallsAwayFromIt(int frame)
    {
        var image = TestRender.Frame("planar-shadows", frame);
        var light = PlanarShadows.LightAt(Seconds(frame));
        ShadowsGeometry.AssertLightMarkerAt(image, light, ShadowStage.HighEye, ShadowStage.HighTarget, $"planar-shadows frame {frame}");
        ShadowsGeometry.AssertShadowFallsAwayFromTheLight(image, light, ShadowStage.HighEye, ShadowStage.HighTarget, $"planar-shadows frame {frame}");
    }
}
