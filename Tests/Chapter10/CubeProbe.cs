using Math_Implementation;
using Tests.Support;
using GameHosting.Imaging;

namespace Tests.Chapter10;

/// <summary>
/// 1.10.1–1.10.2: the coloured cube the vertex-array and VBO scenes draw, checked by their fixtures: the face colours
/// must be where our own matrices put the faces, and the three ways of sending it must give the same pixels.
/// </summary>
public static class CubeProbe
{
    static readonly Matrix4 View = Matrix4.LookAt(new Vector3(-7, 5, -7), new Vector3(0, 0, 0), new Vector3(0, 1, 0));
    static readonly Matrix4 Projection = Matrix4.Perspective(60, TestRender.Width / (float)TestRender.Height, 0.01f, 1000);

    static (int X, int Y) PixelOf(Vector3 world)
    {
        var ndc = Matrix4.MultiplyPoint(Projection * View, world);
        return TestRender.NdcToPixel(ndc.X, ndc.Y);
    }

    /// <summary>The scene's frame is byte for byte the DrawElements cube's.</summary>
    public static void AssertSameAsDrawElements(string scene)
    {
        var diff = ImageDiff.Compare(TestRender.Frame("draw-elements-cube", 0), TestRender.Frame(scene, 0), channelTolerance: 0);
        Assert.That(diff.DifferingPixels, Is.Zero, $"{scene} vs DrawElements: " + diff.Describe());
    }

    /// <summary>
    /// Each visible face's centre lies on the diagonal its two triangles share, so (with perspective-correct
    /// interpolation) its colour is the mean of that diagonal's two corner colours.
    /// </summary>
    public static void AssertFaceCentresBlendTheirDiagonals(string scene)
    {
        var image = TestRender.Frame(scene, 0);
        var top = PixelOf(new Vector3(0, 1, 0));     // +Y: white V4 - blue V7
        var back = PixelOf(new Vector3(0, 0, -1));   // -Z: green V6 - white V8
        var left = PixelOf(new Vector3(-1, 0, 0));   // -X: white V4 - red V5
        Pixels.AssertColor(image, top.X, top.Y, (128, 128, 255), 4, "top face centre");
        Pixels.AssertColor(image, back.X, back.Y, (128, 255, 128), 4, "-Z face centre (screen left)");
        Pixels.AssertColor(image, left.X, left.Y, (255, 128, 128), 4, "-X face centre (screen right)");
        // Near the corners the corner colours show: V6 (1,-1,-1) green, V5 (-1,-1,-1) red, V7 (1,1,-1) blue.
        var nearGreen = PixelOf(new Vector3(0.9f, -0.9f, -1));
        var nearRed = PixelOf(new Vector3(-1, -0.9f, -0.1f));
        Assert.That(image[nearGreen.X, nearGreen.Y].G, Is.GreaterThan(200), "near the green corner");
        Assert.That(image[nearRed.X, nearRed.Y].R, Is.GreaterThan(200), "near the red corner");
        // Outside the cube: the grey floor (drawn without depth test, under the cube).
        var floor = PixelOf(new Vector3(3, 0, 3));
        Assert.That(image[floor.X, floor.Y].R, Is.InRange(95, 135), "floor");
    }
}
