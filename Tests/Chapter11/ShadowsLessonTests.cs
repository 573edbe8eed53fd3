using GameApplication.Chapters.C11_AdvancedTopics;
using GameFramework.Imaging;
using Tests.Support;
using GameHosting.Imaging;

namespace Tests.Chapter11;

/// <summary>The variant pairs of 1.11 part 2 (hack and right outline, acne and offset, blur and none, …) that
/// the catalogue lists in MustDiffer: their goldens must differ in more than a few pixels.</summary>
public class ShadowsLessonTests
{
    static IEnumerable<TestCaseData> Pairs() =>
        ShadowScenes.All.SelectMany(s => (s.MustDiffer ?? []).Select(d =>
            new TestCaseData(s.Id, d.Frame, d.OtherId, d.OtherFrame, d.Why).SetName($"{{m}}({s.Id} {d.Frame} vs {d.OtherId} {d.OtherFrame})")));

    [TestCaseSource(nameof(Pairs))]
    public void VariantGoldensDiffer(string id, int frame, string otherId, int otherFrame, string why)
    {
        var a = Png.Read(Path.Combine(GoldenComparer.GoldenRoot, id, $"frame-{frame}.png"));
        var b = Png.Read(Path.Combine(GoldenComparer.GoldenRoot, otherId, $"frame-{otherFrame}.png"));
        var diff = ImageDiff.Compare(a, b, channelTolerance: 8);
        Assert.That(diff.Fraction, Is.GreaterThan(0.002), $"{why}: {diff.Describe()}");
    }
}
