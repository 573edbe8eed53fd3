using GameApplication.Chapters.C05_Transformations;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.9.1 the parent-child exercise: each body pushed inside its parent's frame.</summary>
[TestOf(typeof(ParentChild))]
public class ParentChildTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("parent-child", 0, AxesProbe.Robot, "XYZ");

    /// <summary>
    /// Each body's centre is its parent's frame times its own Rotate·Translate: Phobos and Deimos ride on Mars's
    /// frame, the Moon on the Earth's. A child drawn after its parent's Pop (or with the parent's scale in its frame)
    /// lands elsewhere and the colour at the centre is the grid's or the background.
    /// </summary>
    [Test]
    public void EachChildIsPlacedInItsParentsFrame()
    {
        var image = TestRender.Frame("parent-child", 0, 800, 600);
        var pv = RobotProjection * RobotView;
        var sun = Matrix4.Translate(new Vector3(0, 2, 0));
        Matrix4 Orbit(Matrix4 parent, float degrees, float radius) => parent * Matrix4.AngleAxis(degrees, 0, 1, 0) * Matrix4.Translate(new Vector3(radius, 0, 0));
        var mars = Orbit(sun, 30, 6);
        var earth = Orbit(sun, 200, 3.5f);
        AssertAt(image, pv * sun, Origin, Yellow, "sun");
        AssertAt(image, pv * mars, Origin, (204, 51, 26), "Mars");
        AssertAt(image, pv * Orbit(mars, -15, 1), Origin, (178, 178, 178), "Phobos, 1 from Mars");
        AssertAt(image, pv * Orbit(mars, 250, 1.5f), Origin, (255, 255, 255), "Deimos, 1.5 from Mars");
        AssertAt(image, pv * earth, Origin, (0, 77, 255), "Earth");
        AssertAt(image, pv * Orbit(earth, 60, 1), Origin, (204, 204, 204), "the Moon, 1 from the Earth");
    }
}
