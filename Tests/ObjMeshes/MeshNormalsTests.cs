using System.Globalization;
using System.Text;
using GameFramework;

namespace Tests.ObjMeshes;

/// <summary>Normals from geometry for files that give none: faces by winding, smoothing by angle, no NaN ever.</summary>
public class MeshNormalsTests
{
    static readonly string MeshFolder = Path.Combine(AppContext.BaseDirectory, "ObjMeshes", "Meshes");

    static (float X, float Y, float Z) NormalAt(float[] normals, int corner) => (normals[corner * 3], normals[corner * 3 + 1], normals[corner * 3 + 2]);

    [Test]
    public void A_face_normal_follows_the_winding_at_any_scale()
    {
        float[] ccw = [0, 0, 0, 1, 0, 0, 0, 1, 0], cw = [0, 0, 0, 0, 1, 0, 1, 0, 0];
        Assert.That(MeshNormals.Face(ccw, 0), Is.EqualTo((0f, 0f, 1f)));
        Assert.That(MeshNormals.Face(cw, 0), Is.EqualTo((0f, 0f, -1f)));
        // Products of 1e-30 underflow a float and of 3e38 overflow it; in double both are a unit vector.
        Assert.That(MeshNormals.Face(ccw.Select(v => v * 1e-30f).ToArray(), 0), Is.EqualTo((0f, 0f, 1f)));
        Assert.That(MeshNormals.Face([-3e38f, 0, 0, 3e38f, 0, 0, 0, 3e38f, 0], 0), Is.EqualTo((0f, 0f, 1f)));
        Assert.That(MeshNormals.Face([1, 1, 1, 2, 2, 2, 3, 3, 3], 0), Is.EqualTo((0f, 0f, 0f)), "no area: zero, not NaN");
    }

    [Test]
    public void A_cube_keeps_six_flat_faces()
    {
        var mesh = ObjLoader.Load(Path.Combine(MeshFolder, "cube.obj"));
        var normals = MeshNormals.Smooth(mesh.Positions);
        for (int corner = 0; corner < mesh.TriangleCount * 3; corner++)
            Assert.That(NormalAt(normals, corner), Is.EqualTo(MeshNormals.Face(mesh.Positions, corner / 3)), $"corner {corner}: 90° edges are creases");
        // Every face of the cube points outward: the normal at a face's corners has the sign of its centre's coordinate.
        for (int t = 0; t < mesh.TriangleCount; t++)
        {
            var (x, y, z) = MeshNormals.Face(mesh.Positions, t);
            float cx = 0, cy = 0, cz = 0;
            for (int k = 0; k < 3; k++) (cx, cy, cz) = (cx + mesh.Positions[t * 9 + k * 3], cy + mesh.Positions[t * 9 + k * 3 + 1], cz + mesh.Positions[t * 9 + k * 3 + 2]);
            Assert.That(x * cx + y * cy + z * cz, Is.GreaterThan(0), $"triangle {t} faces out");
        }
    }

    /// <summary>A UV sphere of 24 segments and 12 rings without normals: smoothed, every corner's normal, the poles' too,
    /// is within 2° of the true one (the radius); its face normals are more than 10° off.</summary>
    [Test]
    public void A_sphere_turns_smooth()
    {
        const int rings = 12, segments = 24;
        var text = new StringBuilder();
        var invariant = CultureInfo.InvariantCulture;
        for (int r = 0; r <= rings; r++)
            for (int s = 0; s < segments; s++)
            {
                double theta = Math.PI * r / rings, phi = 2 * Math.PI * s / segments;
                // Six decimals, as exporters write: the poles' vertices are one point (sin π is 1.2e-16, not 0).
                text.Append(invariant, $"v {Math.Sin(theta) * Math.Cos(phi):F6} {Math.Cos(theta):F6} {-Math.Sin(theta) * Math.Sin(phi):F6}\n");
            }
        for (int r = 0; r < rings; r++)
            for (int s = 0; s < segments; s++)
            {
                int a = r * segments + s + 1, b = r * segments + (s + 1) % segments + 1, c = a + segments, d = b + segments;
                text.Append(invariant, $"f {a} {c} {d} {b}\n");
            }
        var mesh = ObjLoader.Parse(text.ToString(), "sphere.obj");
        var normals = MeshNormals.Smooth(mesh.Positions);
        double worstSmooth = 0, worstFace = 0;
        for (int corner = 0; corner < mesh.TriangleCount * 3; corner++)
        {
            var p = (X: mesh.Positions[corner * 3], Y: mesh.Positions[corner * 3 + 1], Z: mesh.Positions[corner * 3 + 2]);
            var n = NormalAt(normals, corner);
            var f = MeshNormals.Face(mesh.Positions, corner / 3);
            if (f == (0, 0, 0)) continue; // the poles' degenerate triangles of the fan
            worstSmooth = Math.Max(worstSmooth, Math.Acos(Math.Clamp(n.X * p.X + n.Y * p.Y + n.Z * p.Z, -1, 1)) * 180 / Math.PI);
            worstFace = Math.Max(worstFace, Math.Acos(Math.Clamp(f.X * p.X + f.Y * p.Y + f.Z * p.Z, -1, 1)) * 180 / Math.PI);
        }
        Assert.That(worstFace, Is.GreaterThan(10), "the facets are visible without smoothing");
        TestContext.Out.WriteLine($"worst: faces {worstFace:0.0}°, smoothed {worstSmooth:0.0}°");
        Assert.That(worstSmooth, Is.LessThan(2), "smoothed normals are the sphere's own");
    }

    [Test]
    public void Degenerate_and_crowded_corners_give_finite_normals()
    {
        // A fan of 200 triangles around one point (more than are smoothed together) and one triangle without area.
        var p = new List<float>();
        for (int i = 0; i < 200; i++)
        {
            double a = 2 * Math.PI * i / 200, b = 2 * Math.PI * (i + 1) / 200;
            p.AddRange([0, 0, 0.1f, (float)Math.Cos(a), (float)Math.Sin(a), 0, (float)Math.Cos(b), (float)Math.Sin(b), 0]);
        }
        p.AddRange([5, 5, 5, 5, 5, 5, 5, 5, 5]);
        var normals = MeshNormals.Smooth(p.ToArray());
        Assert.That(normals.All(float.IsFinite), Is.True);
        Assert.That(normals[^9..], Is.EqualTo(new float[9]), "a triangle without area has no normal");
        Assert.That(NormalAt(normals, 0), Is.EqualTo(MeshNormals.Face(p.ToArray(), 0)), "the crowded tip keeps its face normal");
    }
}
