using GameFramework;
using GameHosting;
using OpenTK.Graphics.OpenGL;
using Tests.ObjMeshes;

namespace Tests.Chapter10;

/// <summary>1.10.4.3: reference-counted meshes in VBOs, handles as slot indices, a leak warning at shutdown.</summary>
public class MeshManagerTests
{
    OffscreenContext context = null!;
    StringWriter warnings = null!;
    MeshManager manager = null!;
    string other = null!;

    [SetUp]
    public void SetUp()
    {
        context = new OffscreenContext(8, 8);
        warnings = new StringWriter();
        manager = new MeshManager(warnings);
        manager.Initialize();
        other = Path.Combine(TestContext.CurrentContext.WorkDirectory, "triangle.obj");
        File.WriteAllText(other, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    }

    [TearDown]
    public void TearDown()
    {
        if (manager.IsInitialized) manager.Shutdown();
        GLCheck.ThrowIfError("mesh manager test");
        context.Dispose();
        warnings.Dispose();
    }

    [Test]
    public void The_same_file_shares_one_model_and_counts_references()
    {
        int a = manager.LoadModel("Assets/Meshes/test_object.obj");
        int b = manager.LoadModel(TestObjectAssetTests.AssetPath); // the same file, absolute
        int c = manager.LoadModel(other);
        Assert.That(b, Is.EqualTo(a));
        Assert.That(c, Is.Not.EqualTo(a));
        Assert.That(manager.GetReferenceCount(a), Is.EqualTo(2));
        Assert.That(manager.GetModel(a), Is.SameAs(manager.GetModel(b)));
        Assert.That(manager.GetModel(a).VertexCount, Is.EqualTo(996 * 3));
        Assert.That(manager.GetModel(c).VertexCount, Is.EqualTo(3));
        Assert.That(manager.LoadedCount, Is.EqualTo(2));
        manager.UnloadModel(a);
        manager.UnloadModel(b);
        manager.UnloadModel(c);
        Assert.That(manager.LoadedCount, Is.Zero);
    }

    [Test]
    public void The_last_unload_deletes_the_buffer_and_frees_the_slot()
    {
        int a = manager.LoadModel(other);
        int buffer = manager.GetModel(a).VertexBuffer;
        Assert.That(GL.IsBuffer(buffer), Is.True);
        var model = manager.GetModel(a);
        manager.UnloadModel(a);
        Assert.That(GL.IsBuffer(buffer), Is.False);
        Assert.That(model.VertexBuffer, Is.EqualTo(-1));
        Assert.Throws<ArgumentException>(() => manager.GetModel(a), "an unloaded handle is refused");
        int again = manager.LoadModel("Assets/Meshes/test_object.obj");
        Assert.That(again, Is.EqualTo(a), "the freed slot is reused");
        manager.UnloadModel(again);
    }

    [Test]
    public void Shutdown_warns_about_each_leaked_mesh_and_deletes_it()
    {
        int a = manager.LoadModel(other);
        manager.LoadModel(other);
        int buffer = manager.GetModel(a).VertexBuffer;
        manager.Shutdown();
        Assert.That(warnings.ToString().Trim(), Is.EqualTo($"warning: mesh still referenced 2 time(s) at shutdown: {other}"));
        Assert.That(GL.IsBuffer(buffer), Is.False);
        Assert.Throws<InvalidOperationException>(() => manager.LoadModel(other), "after Shutdown it needs Initialize again");
    }

    [Test]
    public void A_clean_shutdown_warns_nothing()
    {
        manager.UnloadModel(manager.LoadModel(other));
        manager.Shutdown();
        Assert.That(warnings.ToString(), Is.Empty);
    }

    [Test]
    public void Bad_handles_and_broken_files_are_refused()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => manager.GetModel(0));
        Assert.Throws<ArgumentOutOfRangeException>(() => manager.UnloadModel(-1));
        string broken = Path.Combine(TestContext.CurrentContext.WorkDirectory, "broken.obj");
        File.WriteAllText(broken, "v 0 0 0\nf 1 2 3\n");
        var e = Assert.Throws<InvalidDataException>(() => manager.LoadModel(broken))!;
        Assert.That(e.Message, Does.Contain("broken.obj:2:"));
        Assert.That(manager.LoadedCount, Is.Zero);
    }
}
