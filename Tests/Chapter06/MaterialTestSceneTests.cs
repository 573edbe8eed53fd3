using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.7.1 the material test scene (GameFramework's <see cref="GameFramework.MaterialTestScene"/>, not a chapter scene class, so no [TestOf]): sphere order and the lit spheres.</summary>
public sealed class MaterialTestSceneTests
{
    static readonly (int, int, int) Blue = (0, 0, 255);

    [Test]
    public void MaterialTestScene() =>
        CheckProbes("material-test", 0, ThreeSpheres(MaterialLight, new LightModel(), OracleMaterial.Default, OracleMaterial.Default, OracleMaterial.Default), SphereProbes());

    [Test]
    public void MaterialSpheresAppearRightToLeft()
    {
        var image = TestRender.Frame("material-test-unlit", 0);
        var camera = new OracleCamera(new V3(0, 5, -7), new V3(0, 0, 0), new V3(0, 1, 0), 60, 400, 300);
        int[] xs = new int[3];
        for (int i = 0; i < 3; ++i)
        {
            var (x, y) = Pixel(camera, new V3(-3 + 3 * i, 1, 0));
            xs[i] = x;
            Pixels.AssertColor(image, x, y, Blue, 0, $"sphere {i + 1}");
        }
        Assert.That(xs, Is.Ordered.Descending, "sphere 1 (x = -3) is on the right, sphere 3 on the left");
    }
}
