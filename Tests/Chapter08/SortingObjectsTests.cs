using GameApplication.Chapters.C08_TextureMapping;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter08;

/// <summary>1.8.13: the scene graph's transforms, the far-to-near sort and what it changes on screen.</summary>
[TestOf(typeof(SortingObjects))]
public sealed class SortingObjectsTests
{
    [Test]
    public void WorldTransformChainsParents()
    {
        var root = new GameObject("root") { LocalTransform = Matrix4.Translate(1f, 0f, 0f) };
        var child = root.AddChild(new GameObject("child") { LocalTransform = Matrix4.YRotation(90f) });
        var grandChild = child.AddChild(new GameObject("grandchild") { LocalTransform = Matrix4.Translate(0f, 0f, 2f) });
        // Local z = 2, rotated 90° about Y to x = 2, then moved 1 along x.
        var p = Matrix4.MultiplyPoint(grandChild.WorldTransform, new Vector3(0, 0, 0));
        Assert.That(p.X, Is.EqualTo(3f).Within(1e-5f));
        Assert.That(p.Y, Is.EqualTo(0f).Within(1e-5f));
        Assert.That(p.Z, Is.EqualTo(0f).Within(1e-5f));
        Assert.That(root.WorldTransform.Matrix, Is.EqualTo(root.LocalTransform.Matrix), "the root has no parent");
    }

    [Test]
    public void CameraPositionIsTheInverseViewsTranslation()
    {
        var scene = new Scene("s") { View = SortingObjects.ViewAt(1.3f) };
        var expected = SortingObjects.CameraAt(1.3f);
        Assert.That((scene.CameraPosition - expected).Length, Is.LessThan(1e-4f));
    }

    [Test]
    public void SortListOrdersFarToNear()
    {
        var list = new[] { 3f, 9f, 1f, 9f, 5f }.Select(d => new Scene.RenderCommand
        {
            component = new MeshRenderer([]), worldTransform = new Matrix4(), DistanceToCamera = d,
        }).ToList();
        Scene.SortList(list);
        Assert.That(list.Select(c => c.DistanceToCamera), Is.EqualTo(new[] { 9f, 9f, 5f, 3f, 1f }));
    }

    static float HutDistance(int i, float seconds) =>
        Vector3.Distance(SortingObjects.CameraAt(seconds), SortingObjects.HutPosition(i));

    [Test]
    public void TreeOrderIsNearToFarFromEveryPointOfTheSwing()
    {
        // The huts are parallel planes one behind the other, so the right order is by depth; centre
        // distance must agree with it over the whole swing, or the sort itself would be wrong somewhere.
        for (int frame = 0; frame <= 240; frame += 10)
            Assert.That(Enumerable.Range(0, SortingObjects.HutCount).Select(i => HutDistance(i, frame / 60f)), Is.Ordered.Ascending,
                $"frame {frame}: tree order runs near to far, so drawn unsorted the nearest hut goes first");
    }

    [TestCase(0)]
    [TestCase(120)]
    public void SortingChangesThePictureWhereTheHutsOverlap(int frame)
    {
        var unsorted = TestRender.Frame("sorting-unsorted", frame);
        var sorted = TestRender.Frame("sorting-sorted", frame);
        int differing = 0;
        for (int y = 0; y < unsorted.Height; y++)
            for (int x = 0; x < unsorted.Width; x++)
                if (unsorted[x, y] != sorted[x, y]) differing++;
        Assert.That(differing, Is.GreaterThan(unsorted.Width * unsorted.Height / 200), "the nearer huts cut holes in the ones behind unless sorted");
    }
}
