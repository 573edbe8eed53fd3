using GameApplication.Chapters.C08_TextureMapping;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter08;

/// <summary>1.8.13: the scene graph's transforms, the far-to-near sort and what it changes on screen.</summary>
[TestFixture]
public sealed class SortingTests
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
        Vector3.Distance(SortingObjects.CameraAt(seconds), new Vector3(-1.8f + 1.2f * i, 1.5f, 0f));

    [Test]
    public void TreeOrderIsWrongFromTheLeftAndRightFromTheRight()
    {
        float end = SortingObjects.SwingSeconds;
        Assert.That(Enumerable.Range(0, 4).Select(i => HutDistance(i, 0f)), Is.Ordered.Ascending, "frame 0: left to right is near to far");
        Assert.That(Enumerable.Range(0, 4).Select(i => HutDistance(i, end)), Is.Ordered.Descending, "frame 240: left to right is far to near");

        var unsorted0 = TestRender.Frame("sorting-unsorted", 0);
        var sorted0 = TestRender.Frame("sorting-sorted", 0);
        int differing = 0;
        for (int y = 0; y < 300; y++)
            for (int x = 0; x < 400; x++)
                if (unsorted0[x, y] != sorted0[x, y]) differing++;
        Assert.That(differing, Is.GreaterThan(300), "from the left, sorting changes the picture");

        var unsorted240 = TestRender.Frame("sorting-unsorted", 240);
        var sorted240 = TestRender.Frame("sorting-sorted", 240);
        Assert.That(unsorted240.SameAs(sorted240), Is.True, "from the right, tree order is already far to near");
    }
}
