using GameApplication.Chapters.C10_Optimization;
using GameFramework.Imaging;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using Tests.Support;
using GameHosting.Imaging;

namespace Tests.Chapter10;

/// <summary>The camera scene under its script: the view our maths builds is the one GL's own matrix calls build,
/// and the head is where an independent LookAt puts it.</summary>
[TestOf(typeof(CameraExample))]
public sealed class CameraExampleTests
{
    /// <summary>The same camera, but its view matrix made by GL: rotate by -pitch, -yaw, translate by -position.</summary>
    sealed class GLMatrixCamera : CameraExample
    {
        public override void Update(float dTime)
        {
            base.Update(dTime);
            GL.MatrixMode(MatrixMode.Modelview);
            GL.PushMatrix();
            GL.LoadIdentity();
            GL.Rotate(-camera.Pitch, 1, 0, 0);
            GL.Rotate(-camera.Yaw, 0, 1, 0);
            GL.Translate(-camera.CameraPosition.X, -camera.CameraPosition.Y, -camera.CameraPosition.Z);
            var m = new float[16];
            GL.GetFloat(GetPName.ModelviewMatrix, m);
            GL.PopMatrix();
            viewMatrix = Matrix4.FromOpenGL(m);
        }
    }

    [TestCase(30)]
    [TestCase(60)]
    public void Our_view_matrix_renders_like_gl_rotate_and_translate(int frame)
    {
        var ours = TestRender.Frame("camera", frame);
        var gl = TestRender.Frame(() => new GLMatrixCamera(), frame, 400, 300, Scenes.WalkPastTheHead);
        var diff = ImageDiff.Compare(gl, ours);
        Assert.That(ImageDiff.Passes(diff), Is.True, diff.Describe());
    }

    [Test]
    public void After_the_turn_and_half_the_walk_the_head_is_left_of_centre_where_lookat_puts_it()
    {
        var image = TestRender.Frame("camera", 60);
        float a = MathF.PI / 18;
        var eye = new Vector3(5 * MathF.Sin(a), 0, 10 - 5 * MathF.Cos(a));
        var view = Matrix4.LookAt(eye, eye + new Vector3(MathF.Sin(a), 0, -MathF.Cos(a)), Vector3.UnitY);
        var ndc = Matrix4.MultiplyPoint(Matrix4.Perspective(60, 4f / 3f, 0.01f, 1000) * view, new Vector3(0, 0.3f, 0));
        var (x, y) = TestRender.NdcToPixel(ndc.X, ndc.Y);
        Assert.That(x, Is.InRange(100, 170), "about 20° left of the view direction");
        var (r, g, b, _) = image[x, y];
        Assert.That(g > 60 && r < 40 && b < 40, Is.True, $"green head at ({x},{y}), got ({r},{g},{b})");
        Pixels.AssertColor(image, 390, 10, Pixels.CadetBlue, 0, "sky top right");
    }
}
