using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5.3 Spot light: the position set after the view (world), the direction in Initialize (eye space), and the fix.</summary>
[TestOf(typeof(SpotLightScene))]
public sealed class SpotLightSceneTests
{
    /// <summary>Frame 400: the camera is on the light's side, so the faces the point light at (0, 3, 3) reaches
    /// are on screen — the cube's +Z face and the sphere's near side lit, the floor's pool around (0, 0, 3).</summary>
    [Test]
    public void SpotDemoPointLightLitSide()
    {
        const int frame = 400;
        var camera = OracleCamera.Orbit(frame);
        var oracle = TestScene(camera, 8, [YellowPoint(camera, new V3(0, 3, 3))]);
        var cubeFace = Probe.Object("cube", -1, 0.7, 1.5);
        CheckProbes("spot-light-point", frame, oracle,
            cubeFace, Probe.Object("sphere", 2.3, 1.3, 0.4), Probe.Floor(0.3, 3.2), Probe.Floor(-3, 5), Probe.Floor(4, -3));
        var (x, y, _) = FindPixel(oracle, cubeFace);
        Assert.That(Render("spot-light-point", frame)[x, y].R, Is.GreaterThan(100), "the cube's face toward the light is lit");
    }

    [TestCase(0)]
    [TestCase(360)]
    public void SpotLightCone(int frame)
    {
        var camera = OracleCamera.Orbit(frame);
        var spot = new OracleLight
        {
            Position = (camera.ToEye(new V3(0, 3, 3)), 1), Ambient = Black, Diffuse = Yellow, Specular = White,
            SpotCutoff = 15, SpotExponent = 5, SpotDirection = new V3(0, -1, 0),
        };
        // Where the eye-space "down" axis of the spot meets the floor: the middle of the blob.
        V3 axisWorld = WorldDirection(camera, new V3(0, -1, 0));
        V3 centre = new V3(0, 3, 3) + axisWorld * ((3 + 0.01) / -axisWorld.Y);
        var oracle = TestScene(camera, 8, [spot]);
        CheckProbes("spot-light-cone", frame, oracle,
            Probe.Floor(centre.X, centre.Z), Probe.Floor(centre.X + 0.4, centre.Z), Probe.Floor(centre.X, centre.Z - 0.5),
            Probe.Floor(centre.X + 0.6, centre.Z - 0.6), Probe.Floor(-5, -3));
    }

    [Test]
    public void SpotLightNewDirection()
    {
        // Half an orbit on, the camera looks toward -Z and the eye-space direction (-2,-1,-3) throws the beam
        // across the floor in front of the camera and onto the cube's +Z face.
        const int frame = 360;
        var camera = OracleCamera.Orbit(frame);
        var spot = new OracleLight
        {
            Position = (camera.ToEye(new V3(0, 3, 3)), 1), Ambient = Black, Diffuse = Yellow, Specular = White,
            SpotCutoff = 15, SpotExponent = 5, SpotDirection = new V3(-2, -1, -3),
        };
        V3 axis = WorldDirection(camera, new V3(-2, -1, -3).Normalized);
        V3 onFloor = new V3(0, 3, 3) + axis * (3.01 / -axis.Y);
        var oracle = TestScene(camera, 8, [spot]);
        CheckProbes("spot-light-direction", frame, oracle,
            Probe.Floor(onFloor.X, onFloor.Z), Probe.Floor(onFloor.X + 0.5, onFloor.Z + 0.3), Probe.Object("cube", -0.5, 0.3, 1.5),
            Probe.Object("cube", -1.5, 1.0, 1.5), Probe.Floor(-5, -3), Probe.Floor(2, 4));
    }

    /// <summary>The fix: the direction set after the view is a world direction, so the blob's middle is
    /// under the light at (0, 0, 3) whatever the camera angle.</summary>
    [TestCase(180)]
    [TestCase(360)]
    public void SpotLightWorldDirection(int frame)
    {
        var camera = OracleCamera.Orbit(frame);
        var spot = new OracleLight
        {
            Position = (camera.ToEye(new V3(0, 3, 3)), 1), Ambient = Black, Diffuse = Yellow, Specular = White,
            SpotCutoff = 15, SpotExponent = 5, SpotDirection = camera.DirectionToEye(new V3(0, -1, 0)),
        };
        var oracle = TestScene(camera, 8, [spot]);
        CheckProbes("spot-light-world-direction", frame, oracle,
            Probe.Floor(0.1, 3.1), Probe.Floor(0.5, 3.0), Probe.Floor(0, 2.4), Probe.Floor(1.2, 3), Probe.Floor(-5, -3));
        var (x, y, _) = FindPixel(oracle, Probe.Floor(0.1, 3.1));
        Assert.That(Render("spot-light-world-direction", frame)[x, y].R, Is.GreaterThan(150), "the middle of the blob is under the light");
    }

    [TestCase("spot-light-visualiser", 360)]
    [TestCase("spot-light-direction", 0)]
    public void SpotVisualiserSitsAtTheLight(string id, int frame)
    {
        var image = TestRender.Frame(id, frame);
        var (x, y) = Pixel(OracleCamera.Orbit(frame), new V3(0, 3, 3));
        Pixels.AssertColor(image, x, y, (255, 255, 0), 0, "light marker");
    }
}
