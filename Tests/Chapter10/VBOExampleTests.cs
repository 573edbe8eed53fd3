using GameApplication.Chapters.C10_Optimization;
using GameHosting;
using OpenTK.Graphics.OpenGL;

namespace Tests.Chapter10;

/// <summary>1.10.2.6: the cube from a vertex buffer and an index buffer: the vertex-array cube's pixels, its buffers given back.</summary>
[TestOf(typeof(VBOExample))]
public sealed class VBOExampleTests
{
    [Test]
    public void Face_centres_have_the_blend_of_their_diagonal() => CubeProbe.AssertFaceCentresBlendTheirDiagonals("vbo-cube");

    [Test]
    public void Vbo_cube_renders_exactly_like_the_vertex_array_cube() => CubeProbe.AssertSameAsDrawElements("vbo-cube");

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
