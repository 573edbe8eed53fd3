using System.Globalization;
using GameFramework;

namespace Tests.ObjMeshes;

/// <summary>
/// The stand-in for the book's monkey (Assets/Meshes/test_object.obj) is what the OBJ section says the
/// book's file is like: about a thousand triangles, all <c>v//vn</c>, no texture coordinates, centred,
/// facing +Z; and it is a closed surface wound counter-clockwise from outside, so back-face culling keeps
/// exactly the outside.
/// </summary>
public class TestObjectAssetTests
{
    public static string AssetPath => Path.Combine(AppContext.BaseDirectory, "Assets", "Meshes", "test_object.obj");

    [Test]
    public void Every_face_is_a_v_vn_triangle()
    {
        var faces = File.ReadLines(AssetPath).Where(l => l.StartsWith("f ", StringComparison.Ordinal)).ToList();
        Assert.That(faces, Has.Count.InRange(900, 1100));
        Assert.That(faces.All(f => f.Split(' ').Length == 4 && f.Split(' ').Skip(1).All(c => c.Contains("//"))), Is.True);
        var mesh = ObjLoader.Load(AssetPath);
        Assert.That(mesh.TriangleCount, Is.EqualTo(faces.Count));
        Assert.That(mesh.HasNormals, Is.True);
        Assert.That(mesh.HasTexCoords, Is.False);
    }

    [Test]
    public void Closed_and_wound_outward()
    {
        var positions = File.ReadLines(AssetPath).Where(l => l.StartsWith("v ", StringComparison.Ordinal)).Select(l => l.Split(' ')[1..].Select(c => float.Parse(c, CultureInfo.InvariantCulture)).ToArray()).ToList();
        var faces = File.ReadLines(AssetPath).Where(l => l.StartsWith("f ", StringComparison.Ordinal))
            .Select(l => l.Split(' ')[1..].Select(c => int.Parse(c.Split("//")[0], CultureInfo.InvariantCulture) - 1).ToArray()).ToList();
        // Every directed edge appears once and its reverse once: closed, and consistently wound.
        var edges = new HashSet<(int, int)>();
        foreach (var f in faces)
            for (int i = 0; i < 3; i++)
                Assert.That(edges.Add((f[i], f[(i + 1) % 3])), Is.True, $"edge {f[i]}->{f[(i + 1) % 3]} twice");
        Assert.That(edges.All(e => edges.Contains((e.Item2, e.Item1))), Is.True, "an edge without its twin: the mesh has a hole");

        // Outward winding gives a positive enclosed volume (divergence theorem).
        double volume = 0;
        foreach (var f in faces)
        {
            var (a, b, c) = (positions[f[0]], positions[f[1]], positions[f[2]]);
            volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
        }
        Assert.That(volume, Is.GreaterThan(1.5), "head volume (an ellipsoid 0.85 x 0.95 x 0.8 alone is 2.7)");
    }

    [Test]
    public void Each_face_normal_is_the_unit_normal_of_its_triangle()
    {
        var mesh = ObjLoader.Load(AssetPath);
        for (int t = 0; t < mesh.TriangleCount; t++)
        {
            float[] p = mesh.Positions[(t * 9)..(t * 9 + 9)];
            float[] n = mesh.Normals[(t * 9)..(t * 9 + 3)];
            var e1 = (p[3] - p[0], p[4] - p[1], p[5] - p[2]);
            var e2 = (p[6] - p[0], p[7] - p[1], p[8] - p[2]);
            var cross = (e1.Item2 * e2.Item3 - e1.Item3 * e2.Item2, e1.Item3 * e2.Item1 - e1.Item1 * e2.Item3, e1.Item1 * e2.Item2 - e1.Item2 * e2.Item1);
            double length = Math.Sqrt(cross.Item1 * cross.Item1 + cross.Item2 * cross.Item2 + cross.Item3 * cross.Item3);
            double dot = (cross.Item1 * n[0] + cross.Item2 * n[1] + cross.Item3 * n[2]) / length;
            Assert.That(dot, Is.EqualTo(1).Within(1e-4), $"triangle {t}");
        }
    }

    [Test]
    public void Centred_and_facing_plus_z()
    {
        var mesh = ObjLoader.Load(AssetPath);
        var xs = mesh.Positions.Where((_, i) => i % 3 == 0).ToArray();
        var ys = mesh.Positions.Where((_, i) => i % 3 == 1).ToArray();
        var zs = mesh.Positions.Where((_, i) => i % 3 == 2).ToArray();
        Assert.That(xs.Max(), Is.EqualTo(-xs.Min()).Within(1e-3), "symmetric left-right");
        Assert.That(xs.Max(), Is.InRange(1.2f, 1.5f), "ears reach about as far as the book's monkey (1.367)");
        Assert.That(ys.Max(), Is.InRange(0.9f, 1.0f));
        Assert.That(zs.Max(), Is.GreaterThan(-zs.Min() + 0.2f), "the snout sticks out toward +Z");
    }

    [Test]
    public void Has_a_face_eyes_brow_nose_and_ears()
    {
        var v = File.ReadLines(AssetPath).Where(l => l.StartsWith("v ", StringComparison.Ordinal)).Select(l => l.Split(' ')[1..].Select(c => float.Parse(c, System.Globalization.CultureInfo.InvariantCulture)).ToArray()).ToList();
        // The skull alone (0.85 x 0.95 x 0.80) reaches z = 0.72 at the eyes and 0.70 at the brow: the features stand out of it.
        foreach (float side in new[] { -1f, 1f })
        {
            Assert.That(v.Any(p => MathF.Abs(p[0] - side * 0.30f) < 0.08f && MathF.Abs(p[1] - 0.18f) < 0.08f && p[2] > 0.76f), Is.True, $"an eye bulging at x = {side * 0.30}");
            Assert.That(v.Any(p => p[0] * side > 1.2f && p[1] > 0.2f), Is.True, $"an ear at x = {side * 1.3}, above the middle");
        }
        Assert.That(v.Any(p => MathF.Abs(p[0]) < 0.3f && p[1] > 0.40f && p[1] < 0.56f && p[2] > 0.76f), Is.True, "a brow ridge over the eyes");
        Assert.That(v.Any(p => MathF.Abs(p[0]) < 0.1f && p[1] < 0f && p[2] > 1.0f), Is.True, "a nose at the front of the muzzle");
    }
}
