using GameApplication.Chapters.C05_Transformations;
using Tests.Support;

namespace Tests.Chapter05;

/// <summary>1.5.11 the solar system with GL's matrices: each orbit a Rotate then a Translate inside its parent's Push.</summary>
[TestOf(typeof(SolarSystem))]
public class SolarSystemTests
{
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("solar-system", 0, AxesProbe.Robot, "XYZ");

    [TestCase(0)]
    [TestCase(90)]
    [TestCase(300)]
    public void EachBodyIsWhereOurMatricesPutIt(int frame) => Probe.AssertEachBodyIsWhereOurMatricesPutIt("solar-system", frame);

    [Test]
    public void PlanetsMoveBetweenFrames()
    {
        var at0 = Probe.FirstPlanetAt(0);
        var at90 = Probe.FirstPlanetAt(1.5f);
        Assert.That(at0, Is.Not.EqualTo(at90));
        Pixels.AssertColor(TestRender.Frame("solar-system", 90), at90.X, at90.Y, Probe.Green, message: "planet 1 moved on");
    }

    [Test]
    public void SolarSystemHasOneSunAndTwoPlanetsEachWithAMoon()
    {
        Assert.That(SolarSystemLayout.Planets, Has.Length.EqualTo(2));
        foreach (var (planet, moon) in SolarSystemLayout.Planets)
        {
            Assert.That(planet.Radius, Is.GreaterThan(SolarSystemLayout.SunSize + planet.Size + moon.Radius + moon.Size), "the planet and its moon clear the sun");
            Assert.That(moon.Radius, Is.GreaterThan(planet.Size + moon.Size), "the moon clears its planet");
            Assert.That(planet.DegreesPerSecond, Is.Not.Zero);
            Assert.That(moon.DegreesPerSecond, Is.Not.Zero);
        }
    }
}
