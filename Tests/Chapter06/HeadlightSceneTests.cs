using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.4.5 Moving and rotating: the perspective light stays with the camera.</summary>
[TestOf(typeof(HeadlightScene))]
public sealed class HeadlightSceneTests
{
    [TestCase(0)]
    [TestCase(180)]
    public void HeadlightPoolStaysInTheMiddle(int frame)
    {
        var image = TestRender.Frame("moving-lights-headlight", frame);
        var camera = OracleCamera.Orbit(frame);
        // A spot at the eye pointing down the view, cutoff 20, exponent 2, white, black ambient.
        var headlight = new OracleLight
        {
            Position = (new V3(0, 0, 0), 1), Ambient = new V3(0, 0, 0), Diffuse = new V3(1, 1, 1), Specular = new V3(1, 1, 1),
            SpotCutoff = 20, SpotExponent = 2, SpotDirection = new V3(0, 0, -1),
        };
        var oracle = new GouraudOracle(camera, new LightModel(),
            OracleMesh.Plane("floor", 10, -0.01f, 6, OracleMaterial.Default, [headlight]));
        foreach (var (x, y) in new[] { (200, 235), (120, 260), (30, 280), (200, 290) })
        {
            var hit = oracle.Predict(x, y)!;
            var (r, g, b, _) = image[x, y];
            TestContext.Out.WriteLine($"headlight frame {frame}: pixel ({x},{y}) world {hit.Point}: predicted {hit.Colour.ToBytes()}, rendered ({r},{g},{b})");
            Pixels.AssertColor(image, x, y, hit.Colour.ToBytes(), 3, $"floor at {hit.Point}");
        }
    }
}
