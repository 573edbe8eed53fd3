using GameApplication.Chapters.C10_Optimization;
using GameFramework;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter10;

/// <summary>1.10.4.4: TexturedModel through both managers, and an OBJ's texture coordinates the right way up.</summary>
[TestOf(typeof(TexturedModelExample))]
public class TexturedModelExampleTests
{
    [Test]
    public void The_cube_asset_is_six_quads_in_v_vt_vn_form()
    {
        var mesh = ObjLoader.Load(Path.Combine(AppContext.BaseDirectory, "Assets", "Meshes", "cube.obj"));
        Assert.That((mesh.VertexCount, mesh.TexCoordCount, mesh.NormalCount, mesh.FaceCount, mesh.TriangleCount), Is.EqualTo((8, 4, 6, 6, 12)));
        Assert.That(mesh.HasTexCoords && mesh.HasNormals, Is.True);
    }

    [Test]
    public void Two_models_share_one_mesh_and_one_texture()
    {
        TexturedModelExample scene = null!;
        int meshRefs = 0, textureRefs = 0, meshes = 0;
        TestRender.Frame(() => scene = new Probe(s => (meshRefs, textureRefs, meshes) = (
            MeshManager.Instance.GetReferenceCount(s.Left.MeshHandle),
            TextureManager.Instance.GetReferenceCount(s.Left.TextureHandle),
            MeshManager.Instance.LoadedCount)), 0, 64, 48);
        Assert.That(scene.Left.MeshHandle, Is.EqualTo(-1), "handles given back at Shutdown");
        Assert.That((meshRefs, textureRefs, meshes), Is.EqualTo((2, 2, 1)));
    }

    sealed class Probe(Action<TexturedModelExample> look) : TexturedModelExample
    {
        public override void Render()
        {
            base.Render();
            look(this);
        }
    }

    [Test]
    public void The_picture_is_upright_sky_at_the_top_cab_at_the_bottom()
    {
        var image = TestRender.Frame("textured-model", 0);
        var viewProjection = Matrix4.Perspective(60, 4f / 3f, 0.01f, 1000) * Matrix4.LookAt(new Vector3(0, 4, 8), new Vector3(0, 0.5f, 0), Vector3.UnitY);
        (int X, int Y) PixelOf(Vector3 p)
        {
            var ndc = Matrix4.MultiplyPoint(viewProjection, p);
            return TestRender.NdcToPixel(ndc.X, ndc.Y);
        }
        // The left cube's front face (z = 1) spans y 0..2 around x = -2; the taxi art has sky on top.
        var sky = PixelOf(new Vector3(-2.6f, 1.85f, 1));
        var road = PixelOf(new Vector3(-2.6f, 0.2f, 1));
        var (sr, _, sb, _) = image[sky.X, sky.Y];
        var (_, _, rb, _) = image[road.X, road.Y];
        Assert.That(sb, Is.GreaterThan(sr + 40), $"sky blue near the top of the face at {sky}");
        Assert.That(rb, Is.LessThan(sb), "the bottom is less blue than the top");
    }
}
