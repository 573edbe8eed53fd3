using GameApplication.Chapters.C10_Optimization;
using GameFramework;
using GameHosting;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using Tests.ObjMeshes;
using Tests.Support;

namespace Tests.Chapter10;

/// <summary>1.10.3: the book's OBJModel, the OBJ mesh in one consecutive VBO drawn with DrawArrays (its test scene:
/// <see cref="OBJLoadingExampleTests"/>).</summary>
public class ObjModelTests
{
    sealed class ProbedModel(ObjMesh mesh) : OBJModel(mesh)
    {
        public (int Verts, int Normals, int Uvs) FloatCounts => (numVerts, numNormals, numUvs);
    }

    [Test]
    public void The_buffer_holds_positions_then_normals_as_float_counts()
    {
        using var context = new OffscreenContext(8, 8);
        var mesh = ObjLoader.Load(TestObjectAssetTests.AssetPath);
        var model = new ProbedModel(mesh);
        Assert.That(model.FloatCounts, Is.EqualTo((996 * 9, 996 * 9, 0)));
        Assert.That(model.VertexCount, Is.EqualTo(996 * 3), "DrawArrays count is vertices: numVerts / 3");
        GL.BindBuffer(BufferTarget.ArrayBuffer, model.VertexBuffer);
        GL.GetBufferParameter(BufferTarget.ArrayBuffer, BufferParameterName.BufferSize, out int bytes);
        var normalsInBuffer = new float[9];
        GL.GetBufferSubData(BufferTarget.ArrayBuffer, new IntPtr(996 * 9 * sizeof(float)), new IntPtr(9 * sizeof(float)), normalsInBuffer);
        GL.BindBuffer(BufferTarget.ArrayBuffer, 0);
        Assert.That(bytes, Is.EqualTo(2 * 996 * 9 * sizeof(float)));
        Assert.That(normalsInBuffer, Is.EqualTo(mesh.Normals[..9]), "normals start right after the positions");
        model.Destroy();
        Assert.That(model.VertexBuffer, Is.EqualTo(-1));
        model.Render(); // a destroyed model draws nothing and raises no error
        GLCheck.ThrowIfError("OBJModel lifetime");
    }

    [Test]
    public void A_model_without_normals_or_uvs_renders_with_the_flags_forced_off()
    {
        var mesh = ObjLoader.Parse("v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n", "triangle.obj");
        var image = TestRender.Frame(() => new DelegateScene(() => new OBJModel(mesh), m => m.Render(true, true)), 0, 40, 40);
        Pixels.AssertColor(image, 20, 25, Pixels.White, 0, "the triangle (asked for normals and UVs it lacks)");
        Pixels.AssertColor(image, 2, 2, Pixels.CadetBlue, 0, "outside the triangle");
    }

    /// <summary>A scene that makes a model in Initialize and draws it with identity matrices.</summary>
    sealed class DelegateScene(Func<OBJModel> make, Action<OBJModel> draw) : Game
    {
        OBJModel model = null!;
        public override void Initialize() => model = make();
        public override void Render() => draw(model);
        public override void Shutdown() => model.Destroy();
    }
}
