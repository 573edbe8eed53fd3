using GameApplication;
using GameFramework.Imaging;
using Tests.Support;
using GameHosting.Imaging;

namespace Tests.Chapter05;

/// <summary>
/// Every "-custom" scene (our Matrix4 / MatrixStack) renders the same picture as its twin made with GL's
/// own matrix calls, at frames 0, 30 and 90. Float rounding differs between our maths and Mesa's, so a
/// few edge pixels may flip (at most 17 of 120,000 on Mesa 22.3); the tolerance allows 0.05%.
/// </summary>
public class TwinTests
{
    /// <summary>The GL/custom twins, from the catalogue: each "-custom" scene and the scene its SameAs names.</summary>
    public static readonly Dictionary<string, string> Twins = SceneCatalog.All
        .Where(s => s.Id.EndsWith("-custom", StringComparison.Ordinal) && s.SameAs != null)
        .ToDictionary(s => s.Id, s => s.SameAs!.OtherId);

    public static IEnumerable<TestCaseData> Cases() =>
        from pair in Twins
        from frame in new[] { 0, 30, 90 }
        select new TestCaseData(pair.Key, pair.Value, frame).SetName($"Twin({pair.Key} = {pair.Value}, frame {frame})");

    [TestCaseSource(nameof(Cases))]
    public void CustomMatricesRenderLikeGLMatrices(string customId, string glId, int frame)
    {
        var custom = TestRender.Frame(customId, frame);
        var gl = TestRender.Frame(glId, frame);
        var diff = ImageDiff.Compare(gl, custom, channelTolerance: 2);
        Assert.That(ImageDiff.Passes(diff, maxFraction: 0.0005), Is.True, $"{customId} vs {glId} at frame {frame}: {diff.Describe()}");
    }

    [Test]
    public void EveryCustomSceneHasATwin()
    {
        var customs = SceneCatalog.All.Where(s => s.Id.EndsWith("-custom", StringComparison.Ordinal)).Select(s => s.Id).ToList();
        Assert.That(customs, Has.Count.GreaterThanOrEqualTo(6), "the custom scenes of 1.5.10-1.5.11");
        Assert.That(customs, Is.EquivalentTo(Twins.Keys), "every -custom scene names its GL twin with SameAs");
        var ids = SceneCatalog.All.Select(s => s.Id).ToHashSet();
        Assert.That(Twins.Values.Where(id => !ids.Contains(id)), Is.Empty, "twins that are not in the catalogue");
    }

    [Test]
    public void TwinsAreNotBlankFrames()
    {
        // Equality would hold trivially for two empty frames: each twin draws its scene.
        foreach (var id in Twins.Values.Distinct())
        {
            var image = TestRender.Frame(id, 0);
            int drawn = 0;
            for (int y = 0; y < image.Height; y++)
                for (int x = 0; x < image.Width; x++)
                    if (image[x, y] != (95, 158, 160, 255)) drawn++;
            Assert.That(drawn, Is.GreaterThan(1000), id);
        }
    }
}
