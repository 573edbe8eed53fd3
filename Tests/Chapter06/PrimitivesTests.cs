using GameFramework;

namespace Tests.Chapter06;

/// <summary>The geometry of <see cref="Primitives"/>, checked without a GL context.</summary>
public class PrimitivesTests
{
    static (double X, double Y, double Z) Cross((double X, double Y, double Z) a, (double X, double Y, double Z) b) =>
        (a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);

    static double Dot((double X, double Y, double Z) a, (double X, double Y, double Z) b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;

    static (double X, double Y, double Z) Sub(PrimitiveVertex a, PrimitiveVertex b) => (a.X - b.X, a.Y - b.Y, a.Z - b.Z);

    /// <summary>Every triangle's geometric normal (from its winding) agrees with its vertex normals, and the
    /// vertex normals are unit length: CCW from the side the normals point to.</summary>
    static void AssertWindingFollowsNormals(IReadOnlyList<PrimitiveVertex> tris, string name)
    {
        Assert.That(tris.Count % 3, Is.EqualTo(0), name);
        for (int i = 0; i < tris.Count; i += 3)
        {
            var face = Cross(Sub(tris[i + 1], tris[i]), Sub(tris[i + 2], tris[i]));
            for (int k = 0; k < 3; ++k)
            {
                var v = tris[i + k];
                var n = ((double)v.NX, (double)v.NY, (double)v.NZ);
                Assert.That(Math.Sqrt(Dot(n, n)), Is.EqualTo(1.0).Within(1e-5), $"{name}: normal length, vertex {i + k}");
                Assert.That(Dot(face, n), Is.GreaterThan(0), $"{name}: triangle {i / 3} winds against its normals");
                Assert.That(v.U, Is.InRange(0f, 1.5f), $"{name}: u of vertex {i + k}");
                Assert.That(v.V, Is.InRange(0f, 1f), $"{name}: v of vertex {i + k}");
            }
        }
    }

    [Test]
    public void CubeIs12TrianglesSpanningMinusOneToOneWithFlatFaceNormals()
    {
        var cube = Primitives.CubeTriangles();
        Assert.That(cube, Has.Count.EqualTo(36));
        AssertWindingFollowsNormals(cube, "cube");
        foreach (var v in cube)
        {
            Assert.That(new[] { Math.Abs(v.X), Math.Abs(v.Y), Math.Abs(v.Z) }, Is.All.EqualTo(1f));
            // A flat face normal: the vertex lies on the face plane the normal points out of.
            Assert.That(v.X * v.NX + v.Y * v.NY + v.Z * v.NZ, Is.EqualTo(1f));
        }
        Assert.That(cube.Select(v => (v.NX, v.NY, v.NZ)).Distinct().Count(), Is.EqualTo(6));
    }

    [TestCase(0, 20)]
    [TestCase(1, 80)]
    [TestCase(2, 320)]
    [TestCase(3, 1280)]
    public void SphereIsASubdividedIcosahedronWithPositionNormals(int ndiv, int triangles)
    {
        var sphere = Primitives.SphereTriangles(ndiv);
        Assert.That(sphere, Has.Count.EqualTo(3 * triangles));
        AssertWindingFollowsNormals(sphere, $"sphere({ndiv})");
        foreach (var v in sphere)
        {
            Assert.That(Math.Sqrt(v.X * v.X + v.Y * v.Y + v.Z * v.Z), Is.EqualTo(1.0).Within(1e-6));
            Assert.That((v.NX, v.NY, v.NZ), Is.EqualTo((v.X, v.Y, v.Z)));
        }
    }

    [Test]
    public void SphereTextureCoordinatesDoNotJumpAcrossATriangle()
    {
        var sphere = Primitives.SphereTriangles(3);
        for (int i = 0; i < sphere.Count; i += 3)
        {
            var us = new[] { sphere[i].U, sphere[i + 1].U, sphere[i + 2].U };
            Assert.That(us.Max() - us.Min(), Is.LessThan(0.25f), $"triangle {i / 3} wraps its u");
        }
    }

    [Test]
    public void TorusHasTrueTubeNormals()
    {
        const float ring = 0.2f, tube = 0.8f;
        var torus = Primitives.TorusTriangles(ring, tube, 6, 12);
        Assert.That(torus, Has.Count.EqualTo(6 * 12 * 6));
        AssertWindingFollowsNormals(torus, "torus");
        foreach (var v in torus)
        {
            // The centre of the tube nearest the vertex lies on the circle of radius 0.8 in the XY plane;
            // the true normal points from there to the vertex, with length equal to the tube radius.
            double len = Math.Sqrt(v.X * v.X + v.Y * v.Y);
            var centre = (v.X / len * tube, v.Y / len * tube, 0.0);
            var offset = (v.X - centre.Item1, v.Y - centre.Item2, (double)v.Z);
            Assert.That(Math.Sqrt(Dot(offset, offset)), Is.EqualTo(ring).Within(1e-6));
            Assert.That(offset.Item1 / ring, Is.EqualTo(v.NX).Within(1e-5));
            Assert.That(offset.Item2 / ring, Is.EqualTo(v.NY).Within(1e-5));
            Assert.That(offset.Item3 / ring, Is.EqualTo(v.NZ).Within(1e-5));
        }
        // The inner side of the ring faces the hole: normalising the position would point it outwards.
        var inner = torus.MinBy(v => v.X * v.X + v.Y * v.Y);
        Assert.That(inner.X * inner.NX + inner.Y * inner.NY, Is.LessThan(0));
        Assert.That(torus.Max(v => Math.Sqrt(v.X * v.X + v.Y * v.Y)), Is.EqualTo(1.0).Within(0.03));
    }

    [TestCase(0, 2)]
    [TestCase(1, 8)]
    [TestCase(4, 512)]
    public void PlaneIsSubdividedIntoFourToTheLevelQuadsFacingUp(int subdiv, int triangles)
    {
        var plane = Primitives.PlaneTriangles(10, -0.01f, subdiv);
        Assert.That(plane, Has.Count.EqualTo(3 * triangles));
        AssertWindingFollowsNormals(plane, $"plane({subdiv})");
        Assert.That(plane.Select(v => v.Y), Is.All.EqualTo(-0.01f));
        Assert.That(plane.Min(v => v.X), Is.EqualTo(-10f));
        Assert.That(plane.Max(v => v.Z), Is.EqualTo(10f));
        Assert.That(plane.Select(v => (v.NX, v.NY, v.NZ)), Is.All.EqualTo((0f, 1f, 0f)));
    }

    [Test]
    public void BadArgumentsGiveAClearError()
    {
        Assert.That(() => Primitives.SphereTriangles(-1), Throws.TypeOf<ArgumentOutOfRangeException>().With.Message.Contains("ndiv -1"));
        Assert.That(() => Primitives.SphereTriangles(99), Throws.TypeOf<ArgumentOutOfRangeException>().With.Message.Contains("ndiv 99"));
        Assert.That(() => Primitives.TorusTriangles(0.2f, 0.8f, 2, 12), Throws.TypeOf<ArgumentOutOfRangeException>().With.Message.Contains("numc 2"));
        Assert.That(() => Primitives.TorusTriangles(-1f, 0.8f), Throws.TypeOf<ArgumentOutOfRangeException>().With.Message.Contains("ringRadius -1"));
        Assert.That(() => Primitives.PlaneTriangles(1, 0, 12), Throws.TypeOf<ArgumentOutOfRangeException>().With.Message.Contains("subdiv 12"));
    }
}
