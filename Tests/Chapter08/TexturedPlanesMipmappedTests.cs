using System.Globalization;
using GameApplication.Chapters.C08_TextureMapping;
using GameFramework;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;
using Tests.Support;

namespace Tests.Chapter08;

/// <summary>
/// 1.8.10 follow-along: S6 with mipmaps, seen from far enough that its textures are minified. The lesson check renders
/// the same scene with the lesson taken out (every texture's min filter back to Linear) and the two must differ
/// visibly, the mipmapped one smoother.
/// </summary>
[TestOf(typeof(TexturedPlanesMipmapped))]
public sealed class TexturedPlanesMipmappedTests
{
    /// <summary>The scene with its lesson taken out: after its Initialize every texture it made gets the Linear min filter
    /// back, so the mip chains it generated are never read.</summary>
    sealed class WithoutMipmaps(Game scene) : Game
    {
        public int Reset { get; private set; }

        public override void Initialize()
        {
            int first = GL.GenTexture(); // the free name the scene's first texture will get
            GL.DeleteTexture(first);
            scene.Input = Input;
            scene.Initialize();
            for (int id = first; id < first + 16; id++)
            {
                if (!GL.IsTexture(id)) continue;
                GL.BindTexture(TextureTarget.Texture2D, id);
                GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.Linear);
                Reset++;
            }
            GL.BindTexture(TextureTarget.Texture2D, 0);
        }

        public override void Update(float dTime) => scene.Update(dTime);
        public override void Render() => scene.Render();
        public override void Resize(int width, int height)
        {
            base.Resize(width, height);
            scene.Resize(width, height);
        }
        public override void Shutdown() => scene.Shutdown();
    }

    /// <summary>Mean absolute step between neighbouring pixels (right and down, all three channels) over the taxi quad's
    /// upper half (sky, arrow, fare panel: in front of no house): aliasing shows as larger steps.</summary>
    static double Roughness(RgbaImage image)
    {
        var view = TexturedPlanesMipmapped.View;
        var quad = new[] { (0f, 0f), (1f, 0f), (1f, 0.45f), (0f, 0.45f) }
            .Select(c => Projector.ToPixel(PlanesProbe.TaxiPoint(c.Item1, c.Item2), view, image.Width, image.Height)).ToArray();
        double sum = 0;
        int count = 0;
        for (int y = 0; y < image.Height - 1; y++)
            for (int x = 0; x < image.Width - 1; x++)
            {
                if (!PlanesProbe.InsideQuad(quad, x, y) || !PlanesProbe.InsideQuad(quad, x + 1, y) || !PlanesProbe.InsideQuad(quad, x, y + 1)) continue;
                var (p, r, d) = (image[x, y], image[x + 1, y], image[x, y + 1]);
                sum += Math.Abs(p.R - r.R) + Math.Abs(p.G - r.G) + Math.Abs(p.B - r.B) + Math.Abs(p.R - d.R) + Math.Abs(p.G - d.G) + Math.Abs(p.B - d.B);
                count++;
            }
        Assert.That(count, Is.GreaterThan(400), "the taxi's upper half covers enough pixels to measure");
        return sum / count;
    }

    [Test]
    public void MinifiedFromAfarMipmapsVisiblyChangeThePictureAndSmoothIt()
    {
        const int width = TestRender.GoldenWidth, height = TestRender.GoldenHeight;
        var mipmapped = TestRender.Frame("textured-planes-mipmapped", 0, width, height);
        var without = new WithoutMipmaps(new TexturedPlanesMipmapped());
        var plain = TestRender.Frame(() => without, 0, width, height);
        Assert.That(without.Reset, Is.EqualTo(2), "the taxi and the houses textures");
        var diff = Visible.Difference(plain, mipmapped);
        double rough = Roughness(plain), smooth = Roughness(mipmapped);
        TestContext.Out.WriteLine(string.Create(CultureInfo.InvariantCulture,
            $"visibly different: {diff.Differing} of {diff.Drawn} drawn pixels ({diff.Share:P2}); roughness without {rough:F1}, with {smooth:F1}"));
        Assert.That(diff.Share, Is.GreaterThanOrEqualTo(LessonTests.LeastMinFraction), "mipmaps must change what a student sees");
        Assert.That(smooth, Is.LessThan(rough * 0.8), "the mipmapped taxi is smoother than the one sampled from level 0 alone");
    }

    [Test]
    public void TheTexturesAreMinifiedFromThisCamera()
    {
        // The taxi's 256 texels across its 4-unit top edge, at the golden size.
        static float TopEdgePixels(Math_Implementation.Matrix4 view)
        {
            var a = Projector.ToPixel(PlanesProbe.TaxiPoint(0, 0), view, TestRender.GoldenWidth, TestRender.GoldenHeight);
            var b = Projector.ToPixel(PlanesProbe.TaxiPoint(1, 0), view, TestRender.GoldenWidth, TestRender.GoldenHeight);
            return MathF.Sqrt((a.X - b.X) * (a.X - b.X) + (a.Y - b.Y) * (a.Y - b.Y));
        }
        float far = TopEdgePixels(TexturedPlanesMipmapped.View), near = TopEdgePixels(TexturedPlanes.View);
        Assert.That(256 / far, Is.GreaterThan(3), $"from this camera the taxi's top edge is {far:F0} pixels: several texels a pixel");
        Assert.That(256 / near, Is.LessThan(2), $"from the book's camera it is {near:F0} pixels: hardly minified, mipmaps change little");
        // The scene's Render writes the camera out: the taxi's sky is where this view puts it.
        var sky = Projector.ToPixelIndex(PlanesProbe.TaxiPoint(0.45f, 0.25f), TexturedPlanesMipmapped.View, TestRender.GoldenWidth, TestRender.GoldenHeight);
        var p = TestRender.Frame("textured-planes-mipmapped", 0, TestRender.GoldenWidth, TestRender.GoldenHeight)[sky.X, sky.Y];
        Assert.That(p.B, Is.GreaterThan(p.R + 60), $"the taxi's sky at {sky}: {p}");
    }
}
