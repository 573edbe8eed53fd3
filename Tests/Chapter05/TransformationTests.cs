using GameApplication;

namespace Tests.Chapter05;

/// <summary>
/// The exercise list of sections 1.4 and 1.5 against the catalogue (the scenes' own checks are in their fixtures,
/// <c>&lt;Scene&gt;Tests</c>).
/// </summary>
public class TransformationTests
{
    static readonly string[] Exercises =
    [
        "polygon-modes", "culling", "polygon-smooth",
        "rotate", "scale-quarter", "box-demo", "matrix-stack", "ortho-aspect", "mr-roboto-elbow", "mr-roboto", "matrix-storage",
        "parent-child", "mr-roboto-custom", "solar-system", "solar-system-custom",
    ];

    [Test]
    public void EveryExerciseOfSectionsOneFourAndOneFiveIsMarkedWithAPrompt()
    {
        var ours = SceneCatalog.All.Where(s => s.Chapter is "1.4" or "1.5").ToList();
        Assert.That(ours.Where(s => s.IsExercise).Select(s => s.Id), Is.EquivalentTo(Exercises));
        foreach (var s in ours.Where(s => s.IsExercise))
            Assert.That(s.Teaches, Does.StartWith("Exercise: ").And.Contain("Reference"), s.Id);
    }
}
