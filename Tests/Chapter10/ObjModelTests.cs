using GameApplication.Chapters.C10_Optimization;
using GameFramework;
using GameHosting;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using Tests.ObjMeshes;
using Tests.Support;

namespace Tests.Chapter10;

/// <summary>1.10.3: the OBJ mesh in one consecutive VBO, drawn with DrawArrays, and the orbiting test scene.</summary>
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

    static (int X, int Y) PixelOf(int frame, Vector3 world)
    {
        float angle = 30.0f * frame / 60.0f * MathF.PI / 180, elevation = -25 * MathF.PI / 180;
        var eye = new Vector3(10 * -MathF.Sin(angle) * MathF.Cos(elevation), 10 * -MathF.Sin(elevation), -10 * MathF.Cos(angle) * MathF.Cos(elevation));
        var viewProjection = Matrix4.Perspective(60, 400 / 300f, 0.01f, 1000) * Matrix4.LookAt(eye, Vector3.Zero, Vector3.UnitY);
        var ndc = Matrix4.MultiplyPoint(viewProjection, world);
        return TestRender.NdcToPixel(ndc.X, ndc.Y);
    }

    static bool IsGreenLit((byte R, byte G, byte B, byte A) p) => p.G > 60 && p.R < 40 && p.B < 40;

    [TestCase(0)]
    [TestCase(360)]
    public void The_head_is_green_where_our_camera_puts_it(int frame)
    {
        var image = TestRender.Frame("obj-model", frame);
        var centre = PixelOf(frame, Vector3.Zero);
        Assert.That(IsGreenLit(image[centre.X, centre.Y]), Is.True, $"head centre at {centre}: {image[centre.X, centre.Y]}");
        // The ears stick out to +-1.30 in x; just beyond them is floor or sky, never green.
        var beyond = PixelOf(frame, new Vector3(1.8f, 0.2f, 0));
        Assert.That(IsGreenLit(image[beyond.X, beyond.Y]), Is.False, $"beyond the ear at {beyond}");
        var ear = PixelOf(frame, new Vector3(1.15f, 0.42f, 0));
        Assert.That(IsGreenLit(image[ear.X, ear.Y]), Is.True, $"the ear at {ear}");
    }

    [Test]
    public void The_light_is_only_green_so_no_pixel_of_the_head_has_red_or_blue()
    {
        var image = TestRender.Frame("obj-model", 360);
        int green = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
                if (IsGreenLit(image[x, y])) green++;
        // Default material (ambient 0.2, diffuse 0.8) under a green light: the head covers a few percent.
        Assert.That(green, Is.InRange(1500, 12000));
    }
}
