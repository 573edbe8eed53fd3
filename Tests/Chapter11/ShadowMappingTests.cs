using GameApplication.Chapters.C11_AdvancedTopics;

namespace Tests.Chapter11;

/// <summary>1.11.10 Shadow Mapping: at floor points the light cannot see (by our own ray casting) the picture is dark,
/// elsewhere lit, with the probes and threshold of <see cref="ShadowVolumesTests"/> (the same set, the same camera).</summary>
[TestOf(typeof(ShadowMapping))]
public sealed class ShadowMappingTests
{
    [TestCase(0)]
    [TestCase(240)]
    public void FloorIsDarkExactlyWhereTheLightIsBlocked(int frame) =>
        ShadowVolumesTests.AssertFloorDarkWhereTheLightIsBlocked("shadow-mapping", frame);

    [Test]
    public void TheLightIsOnScreenAndTheShadowFallsAwayFromIt() =>
        ShadowVolumesTests.AssertTheLightIsOnScreenAndTheShadowFallsAwayFromIt("shadow-mapping");

    [Test]
    public void TheHeadShadowsItself() => ShadowVolumesTests.AssertTheHeadShadowsItself("shadow-mapping");
}
