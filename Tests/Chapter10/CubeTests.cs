using GameApplication.Chapters.C10_Optimization;
using GameHosting;
using GameFramework.Imaging;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using Tests.Support;
using GameHosting.Imaging;

namespace Tests.Chapter10;

/// <summary>
/// 1.10.1–1.10.2: the vertex-array cube (DrawArrays and DrawElements) and the VBO cube. The three must
/// render the same pixels, the face colours must be where our own matrices put the faces, and the VBO
/// version must give its buffers back.
/// </summary>
public class CubeTests
{
    static readonly Matrix4 View = Matrix4.LookAt(new Vector3(-7, 5, -7), new Vector3(0, 0, 0), new Vector3(0, 1, 0));
    static readonly Matrix4 Projection = Matrix4.Perspective(60, TestRender.Width / (float)TestRender.Height, 0.01f, 1000);

    static (int X, int Y) PixelOf(Vector3 world)
    {
        var ndc = Matrix4.MultiplyPoint(Projection * View, world);
        return TestRender.NdcToPixel(ndc.X, ndc.Y);
    }

    [Test]
    public void Vbo_cube_renders_exactly_like_the_vertex_array_cubes()
    {
        var elements = TestRender.Frame("draw-elements-cube", 0);
        var arrays = TestRender.Frame("draw-arrays-cube", 0);
        var vbo = TestRender.Frame("vbo-cube", 0);
        var againstArrays = ImageDiff.Compare(elements, arrays, channelTolerance: 0);
        var againstVbo = ImageDiff.Compare(elements, vbo, channelTolerance: 0);
        Assert.That(againstArrays.DifferingPixels, Is.Zero, "DrawArrays vs DrawElements: " + againstArrays.Describe());
        Assert.That(againstVbo.DifferingPixels, Is.Zero, "VBO vs DrawElements: " + againstVbo.Describe());
    }

    // Each visible face's centre lies on the diagonal its two triangles share, so (with perspective-
    // correct interpolation) its colour is the mean of that diagonal's two corner colours.
    [TestCase("draw-elements-cube")]
    [TestCase("draw-arrays-cube")]
    [TestCase("vbo-cube")]
    public void Face_centres_have_the_blend_of_their_diagonal(string scene)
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

    sealed class ProbedVbo : VBOExample
    {
        public int Vertices => vertexBuffer;
        public int Indices => indexBuffer;
        public int Count => numIndices;
    }

    [Test]
    public void Vbo_cube_deletes_its_buffers_on_shutdown_and_leaves_nothing_bound()
    {
        using var context = new OffscreenContext(64, 48);
        var scene = new ProbedVbo();
        scene.Initialize();
        scene.Resize(64, 48);
        int vertices = scene.Vertices, indices = scene.Indices;
        Assert.That(scene.Count, Is.EqualTo(36));
        Assert.That(GL.IsBuffer(vertices) && GL.IsBuffer(indices), Is.True, "buffers exist after Initialize");
        Assert.That(GL.GetInteger(GetPName.ArrayBufferBinding), Is.Zero, "Initialize leaves no array buffer bound");
        Assert.That(GL.GetInteger(GetPName.ElementArrayBufferBinding), Is.Zero, "Initialize leaves no element buffer bound");
        scene.Render();
        Assert.That(GL.GetInteger(GetPName.ArrayBufferBinding), Is.Zero, "Render leaves no array buffer bound");
        scene.Shutdown();
        Assert.That(GL.IsBuffer(vertices) || GL.IsBuffer(indices), Is.False, "buffers deleted");
        Assert.That((scene.Vertices, scene.Indices), Is.EqualTo((-1, -1)));
        GLCheck.ThrowIfError("VBO cube lifetime");
    }
}
