using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using GameHosting.Imaging;

namespace Tests.Textures;

/// <summary>
/// Book 1.8.8: v = 0 is the picture's top row. A texture whose top half is red and bottom half blue is put on
/// the primitives; the red must be at the top of every side face of the cube, of the sphere, and of the floor
/// seen from above with -Z up — the way the taxi stands upright on the sorting scene's cube.
/// </summary>
[TestFixture]
public sealed class PrimitiveTextureOrientationTests
{
    static readonly (byte R, byte G, byte B) Top = (220, 20, 20), Bottom = (20, 20, 220);
    string path = "";

    [OneTimeSetUp]
    public void WriteTexture()
    {
        var image = new RgbaImage(8, 8);
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 8; x++)
                image[x, y] = y < 4 ? (Top.R, Top.G, Top.B, (byte)255) : (Bottom.R, Bottom.G, Bottom.B, (byte)255);
        path = Path.Combine(Path.GetTempPath(), $"opengl1x-top-red-{Guid.NewGuid():N}.png");
        PngWriter.Write(path, image);
    }

    [OneTimeTearDown]
    public void DeleteTexture() => File.Delete(path);

    /// <summary>One primitive, textured and unlit, seen from <paramref name="eye"/> (looking at the origin, up +Y or -Z).</summary>
    sealed class Textured(string file, Action draw, Vector3 eye, Vector3 up) : Game
    {
        readonly TextureManager textures = new();
        int handle = -1;

        public override void Initialize()
        {
            textures.Initialize();
            handle = textures.LoadTexture(file, useNearestFiltering: true);
            GL.Enable(EnableCap.DepthTest);
            GL.Enable(EnableCap.CullFace);
        }

        public override void Render()
        {
            GL.MatrixMode(MatrixMode.Projection);
            GL.LoadMatrix(Matrix4.Transpose(Matrix4.Perspective(60f, 1f, 0.1f, 100f)).Matrix);
            GL.MatrixMode(MatrixMode.Modelview);
            GL.LoadMatrix(Matrix4.Transpose(Matrix4.LookAt(eye, new Vector3(0, 0, 0), up)).Matrix);
            GL.Enable(EnableCap.Texture2D);
            GL.BindTexture(TextureTarget.Texture2D, textures.GetGLHandle(handle));
            GL.Color3(1f, 1f, 1f);
            draw();
            GL.BindTexture(TextureTarget.Texture2D, 0);
            GL.Disable(EnableCap.Texture2D);
        }

        public override void Shutdown()
        {
            textures.UnloadTexture(handle);
            textures.Shutdown();
        }
    }

    void AssertUpright(Action draw, Vector3 eye, Vector3 up, string what)
    {
        var image = OffscreenHost.RenderFrame(() => new Textured(path, draw, eye, up), 0, 60, 60);
        var (tr, tg, tb, _) = image[30, 22];
        var (br, bg, bb, _) = image[30, 38];
        Assert.That((tr, tg, tb), Is.EqualTo(Top), $"{what}: the picture's top row (v = 0) belongs at the top of the screen");
        Assert.That((br, bg, bb), Is.EqualTo(Bottom), $"{what}: the picture's bottom row (v = 1) belongs at the bottom");
    }

    [TestCase(0f, 0f, 5f, TestName = "Cube_front_face_+Z_is_upright")]
    [TestCase(5f, 0f, 0f, TestName = "Cube_right_face_+X_is_upright")]
    [TestCase(0f, 0f, -5f, TestName = "Cube_back_face_-Z_is_upright")]
    [TestCase(-5f, 0f, 0f, TestName = "Cube_left_face_-X_is_upright")]
    public void CubeSideFace(float x, float y, float z) =>
        AssertUpright(Primitives.Cube, new Vector3(x, y, z), new Vector3(0, 1, 0), $"cube seen from ({x},{y},{z})");

    [Test]
    public void Cube_top_face_has_the_pictures_top_at_minus_Z() =>
        AssertUpright(Primitives.Cube, new Vector3(0, 5, 0), new Vector3(0, 0, -1), "cube seen from above, -Z up");

    [Test]
    public void Sphere_has_the_pictures_top_at_its_top_pole() =>
        AssertUpright(() => Primitives.DrawSphere(3), new Vector3(0, 0, 4), new Vector3(0, 1, 0), "sphere seen from +Z");

    [Test]
    public void Plane_has_the_pictures_top_at_its_far_edge() =>
        AssertUpright(() => Primitives.DrawPlane(1f), new Vector3(0, 2.5f, 0), new Vector3(0, 0, -1), "plane seen from above, -Z up");
}
