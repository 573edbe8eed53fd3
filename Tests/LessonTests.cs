using System.Globalization;
using System.Security.Cryptography;
using GameApplication;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using Tests.Support;
using GameHosting.Imaging;

namespace Tests;

/// <summary>
/// A golden proves a picture is stable, not that it shows its lesson. These checks read what the catalogue
/// says each lesson's picture must show: <see cref="SceneInfo.MustDiffer"/> (off vs on, broken vs fixed, kept vs
/// reset: the two pictures must differ visibly) and <see cref="SceneInfo.SameAs"/> (a twin that is equal on
/// purpose: every other byte-identical pair of goldens is listed as a failure).
/// Frames that are goldens are read from Tests/Goldens (the golden tests prove the renders equal them);
/// only frames that are not goldens are rendered, at the goldens' size.
/// </summary>
public class LessonTests
{
    /// <summary>
    /// No lesson may ask for less (a share of the drawn pixels differing visibly): more than the golden tolerance,
    /// <see cref="GoldenComparer.DrawnFraction"/> of the drawn pixels at 2 levels, so two pictures that pass as one golden
    /// cannot pass as a difference. Two scenes of a section that differ less look alike.
    /// </summary>
    public const double LeastMinFraction = 0.005;

    static readonly Dictionary<(string Id, int Frame), RgbaImage> Frames = [];
    static readonly Lock FramesLock = new();

    /// <summary>A scene's frame at the goldens' size: its golden when there is one, else a fresh render.</summary>
    public static RgbaImage FrameOf(string sceneId, int frame)
    {
        lock (FramesLock)
        {
            if (Frames.TryGetValue((sceneId, frame), out var cached)) return cached;
            var scene = SceneCatalog.Find(sceneId);
            string golden = GoldenPath(sceneId, frame);
            var image = scene.GoldenFrames.Contains(frame) && File.Exists(golden)
                ? Png.Read(golden)
                : OffscreenHost.RenderFrame(scene.Create, frame, TestRender.GoldenWidth, TestRender.GoldenHeight, scene.Script, everyFrame: scene.EveryFrame);
            Frames[(sceneId, frame)] = image;
            return image;
        }
    }

    static string GoldenPath(string sceneId, int frame) => Path.Combine(GoldenComparer.GoldenRoot, sceneId, $"frame-{frame}.png");

    public static IEnumerable<TestCaseData> DifferenceCases() =>
        from scene in SceneCatalog.All
        from d in scene.MustDiffer ?? []
        select new TestCaseData(scene.Id, d.Frame, d.OtherId, d.OtherFrame, d.Why, d.MinFraction)
            .SetName($"MustDiffer({scene.Id} frame {d.Frame} vs {d.OtherId} frame {d.OtherFrame})");

    [TestCaseSource(nameof(DifferenceCases))]
    public void LessonPicturesDiffer(string sceneId, int frame, string otherId, int otherFrame, string why, double minFraction)
    {
        Assert.That(minFraction, Is.GreaterThanOrEqualTo(LeastMinFraction), $"{sceneId}: MustDiffer asks for less than {LeastMinFraction:P1} of the drawn pixels, which the golden tolerance could call equal");
        var (other, mine) = (FrameOf(otherId, otherFrame), FrameOf(sceneId, frame));
        Assert.That(ImageDiff.Compare(other, mine).SizeMismatch, Is.Null, $"{sceneId} frame {frame} vs {otherId} frame {otherFrame}: sizes differ");
        var diff = Visible.Difference(other, mine);
        Assert.That(diff.Share, Is.GreaterThanOrEqualTo(minFraction),
            $"{sceneId} frame {frame} must differ visibly from {otherId} frame {otherFrame} ({why}), but only {diff.Differing} of the {diff.Drawn} drawn pixels differ by {Visible.Levels} levels or more ({diff.Share.ToString("P3", CultureInfo.InvariantCulture)}, at least {minFraction.ToString("P2", CultureInfo.InvariantCulture)} needed)");
    }

    /// <summary>Scenes joined by SameAs (directly or through a third) are one family of intended twins.</summary>
    static Func<string, string> Families()
    {
        var family = SceneCatalog.All.ToDictionary(s => s.Id, s => s.Id);
        string Root(string id) => family[id] == id ? id : family[id] = Root(family[id]);
        foreach (var scene in SceneCatalog.All)
            if (scene.SameAs is { } twin && family.ContainsKey(twin.OtherId)) family[Root(scene.Id)] = Root(twin.OtherId);
        return Root;
    }

    public static IEnumerable<TestCaseData> SectionCases() =>
        from section in SceneCatalog.All.GroupBy(s => s.Section)
        where section.Count() > 1
        select new TestCaseData(section.Key).SetName($"LookDifferent(section {section.Key})");

    /// <summary>
    /// Two scenes of one section are two lessons: a student must see them differ. A pair whose goldens differ in
    /// fewer visible pixels than a MustDiffer asks for fails, unless SameAs says they are twins on purpose.
    /// </summary>
    [TestCaseSource(nameof(SectionCases))]
    public void ScenesOfASectionLookDifferent(string section)
    {
        var root = Families();
        var frames = (from scene in SceneCatalog.All
                      where scene.Section == section
                      from frame in scene.GoldenFrames
                      select (scene.Id, Frame: frame)).ToList();
        var alike = new List<string>();
        foreach (var pair in from a in frames
                             from b in frames
                             where string.CompareOrdinal(a.Id, b.Id) < 0 && root(a.Id) != root(b.Id)
                             group (a.Frame, b.Frame) by (A: a.Id, B: b.Id))
        {
            // The two scenes look alike when no golden frame of one differs visibly from any golden frame of the other.
            var (share, frameA, frameB) = pair.Select(f => (Visible.Difference(FrameOf(pair.Key.A, f.Item1), FrameOf(pair.Key.B, f.Item2)).Share, f.Item1, f.Item2)).Max();
            if (share < LeastMinFraction)
                alike.Add($"{pair.Key.A} vs {pair.Key.B}: at most {share.ToString("P3", CultureInfo.InvariantCulture)} of the drawn pixels differ visibly (frame {frameA} vs frame {frameB})");
        }
        Assert.That(alike, Is.Empty, $"scenes of {section} a student cannot tell apart (make each lesson show, or declare SameAs):" + Environment.NewLine + string.Join(Environment.NewLine, alike));
    }

    [Test]
    public void LessonEntriesNameGoldenFramesOfCatalogueScenes()
    {
        var ids = SceneCatalog.All.ToDictionary(s => s.Id);
        var problems = new List<string>();
        foreach (var scene in SceneCatalog.All)
        {
            foreach (var d in scene.MustDiffer ?? [])
            {
                if (!scene.GoldenFrames.Contains(d.Frame))
                    problems.Add($"{scene.Id}: MustDiffer frame {d.Frame} is not one of its golden frames");
                if (!ids.ContainsKey(d.OtherId)) problems.Add($"{scene.Id}: MustDiffer names unknown scene '{d.OtherId}'");
                if (d.OtherId == scene.Id && d.OtherFrame == d.Frame) problems.Add($"{scene.Id}: MustDiffer compares frame {d.Frame} with itself");
                if (string.IsNullOrWhiteSpace(d.Why)) problems.Add($"{scene.Id}: MustDiffer without a why");
            }
            if (scene.SameAs is { } twin)
            {
                if (!ids.ContainsKey(twin.OtherId)) problems.Add($"{scene.Id}: SameAs names unknown scene '{twin.OtherId}'");
                else if (twin.OtherId == scene.Id) problems.Add($"{scene.Id}: SameAs names itself");
                if (string.IsNullOrWhiteSpace(twin.Why)) problems.Add($"{scene.Id}: SameAs without a why");
            }
        }
        Assert.That(problems, Is.Empty);
    }

    /// <summary>Each golden file of every catalogue scene, by the hash of its bytes.</summary>
    static List<(string Id, int Frame, string Hash)> GoldenHashes() =>
        [.. from scene in SceneCatalog.All
            from frame in scene.GoldenFrames
            let path = GoldenPath(scene.Id, frame)
            where File.Exists(path)
            select (scene.Id, frame, Convert.ToHexString(SHA256.HashData(File.ReadAllBytes(path))))];

    [Test]
    public void EveryByteIdenticalPairOfScenesIsAnIntendedTwin()
    {
        var Root = Families();

        var unexplained = new List<string>();
        foreach (var group in GoldenHashes().GroupBy(g => g.Hash))
        {
            var members = group.ToList();
            for (int i = 0; i < members.Count; i++)
                for (int j = i + 1; j < members.Count; j++)
                {
                    var (a, b) = (members[i], members[j]);
                    if (a.Id == b.Id || Root(a.Id) == Root(b.Id)) continue;
                    unexplained.Add($"{a.Id} frame {a.Frame} = {b.Id} frame {b.Frame}");
                }
        }
        Assert.That(unexplained, Is.Empty,
            "byte-identical goldens of two scenes that no SameAs entry explains (make the lesson show, or say in the catalogue why they are twins):"
            + Environment.NewLine + string.Join(Environment.NewLine, unexplained));
    }

    /// <summary>A SameAs entry is a claim about the pictures: at least one golden of the scene is byte-identical to
    /// one of its twin's (GL/custom twins may differ elsewhere by a few rounded edge pixels, which
    /// Chapter05.TwinTests bounds).</summary>
    [Test]
    public void SameAsTwinsShareAPicture()
    {
        var hashes = GoldenHashes();
        var problems = new List<string>();
        foreach (var scene in SceneCatalog.All)
        {
            if (scene.SameAs is not { } twin) continue;
            var mine = hashes.Where(h => h.Id == scene.Id).Select(h => h.Hash).ToHashSet();
            if (!hashes.Any(h => h.Id == twin.OtherId && mine.Contains(h.Hash)))
                problems.Add($"{scene.Id} says it is the twin of {twin.OtherId} ({twin.Why}), but no golden of the two is byte-identical");
        }
        Assert.That(problems, Is.Empty, string.Join(Environment.NewLine, problems));
    }
}
