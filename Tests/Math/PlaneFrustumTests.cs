using Math_Implementation;

namespace Tests.MathTests;

/// <summary>
/// Plane and Frustum (1.10.5), in one sign convention: Dot(n, x) + d = 0, positive in front, frustum normals
/// pointing inward. Includes the book's inconsistent plane code, to show where it goes wrong.
/// </summary>
public class PlaneFrustumTests
{
    const float Tol = 1e-5f;

    [Test]
    public void ComputePlaneUsesNDotXPlusDAndTheCounterClockwiseNormal()
    {
        Plane p = Plane.ComputePlane(new Vector3(0, 0, 5), new Vector3(1, 0, 5), new Vector3(0, 1, 5));
        MathAssert.Vector(new Vector3(0, 0, 1), p.n, Tol, "a → b → c counter-clockwise seen from +Z");
        Assert.That(p.d, Is.EqualTo(-5f).Within(Tol), "d = −Dot(n, a)");
        Assert.That(Plane.HalfSpace(p, new Vector3(3, -4, 7)), Is.EqualTo(2f).Within(Tol), "2 in front");
        Assert.That(Plane.HalfSpace(p, new Vector3(3, -4, 4)), Is.EqualTo(-1f).Within(Tol), "1 behind");
        Assert.That(p.InFront(new Vector3(0, 0, 5)), Is.True, "on the plane counts as in front");
        Assert.That(p.InFront(new Vector3(0, 0, 4.9f)), Is.False);
    }

    [Test]
    public void ThreePointPlanesContainTheirPoints()
    {
        var random = new Random(1581);
        for (int i = 0; i < 500; i++)
        {
            Vector3 a = random.NextVector(10f), b = random.NextVector(10f), c = random.NextVector(10f);
            if (Vector3.Cross(b - a, c - a).Length < 0.5f) continue;
            Plane p = Plane.ComputePlane(a, b, c);
            Assert.That(p.n.Length, Is.EqualTo(1f).Within(Tol));
            foreach (Vector3 v in new[] { a, b, c, (a + b + c) / 3f })
                Assert.That(Plane.HalfSpace(p, v), Is.EqualTo(0f).Within(1e-4f), "the points lie on their plane");
            Vector3 off = random.NextVector(10f);
            float along = Vector3.Dot(off - a, p.n);
            Assert.That(Plane.HalfSpace(p, off), Is.EqualTo(along).Within(1e-4f), "HalfSpace is the signed distance");
            Plane q = Plane.FromPointAndNormal(b, p.n * 3f);
            Assert.That(Plane.HalfSpace(q, off), Is.EqualTo(along).Within(1e-4f), "point + normal gives the same plane");
            Assert.That(Plane.HalfSpace(p.n, c, off), Is.EqualTo(along).Within(1e-4f), "the alternate (normal, point) test");
        }
        Assert.Throws<ArgumentException>(() => Plane.ComputePlane(Vector3.Zero, Vector3.UnitX, new Vector3(2, 0, 0)), "collinear");
    }

    [Test]
    public void BookAlternateHalfSpaceHasTheOppositeSign()
    {
        // Book: V = PointOnPlane − v, then Dot(N, V). Ours: Dot(n, v − PointOnPlane).
        var n = new Vector3(0, 0, 1);
        var pointOnPlane = new Vector3(0, 0, 5);
        var inFront = new Vector3(0, 0, 8);
        float book = Vector3.Dot(n, pointOnPlane - inFront);
        Assert.That(book, Is.EqualTo(-3f), "the book calls a point 3 in front 'behind'");
        Assert.That(Plane.HalfSpace(n, pointOnPlane, inFront), Is.EqualTo(3f));
    }

    [Test]
    public void NormalizedPlanesGiveDistances()
    {
        var p = new Plane(new Vector3(0, 0, 2), -4); // 2z − 4 = 0: the plane z = 2
        Assert.That(Plane.HalfSpace(p, new Vector3(0, 0, 5)), Is.EqualTo(6f), "raw value scales with |n|");
        Assert.That(p.SignedDistance(new Vector3(0, 0, 5)), Is.EqualTo(3f).Within(Tol));
        Plane unit = Plane.Normalize(p);
        Assert.That(unit.n.Length, Is.EqualTo(1f).Within(Tol));
        Assert.That(Plane.HalfSpace(unit, new Vector3(1, 1, 5)), Is.EqualTo(3f).Within(Tol));
        Plane fromNumbers = Plane.FromNumbers(new Vector4(0, 0, 2, -4));
        Assert.That((fromNumbers.n, fromNumbers.d), Is.EqualTo((p.n, p.d)), "FromNumbers: XYZ → n, W → d");
        Assert.Throws<ArgumentException>(() => Plane.Normalize(new Plane()));
    }

    // The camera chapter's start: at (0,0,10), yaw = pitch = 0, looking down −Z.
    static readonly Vector3 CameraPosition = new(0, 0, 10);

    [Test]
    public void CameraPlaneFacesForward()
    {
        // World points one unit right, left and up of the camera (the book's MultiplyPoint of the basis vectors).
        Matrix4 world = Matrix4.Translate(CameraPosition) * (Matrix4.XRotation(0) * Matrix4.YRotation(0));
        Vector3 right = Matrix4.MultiplyPoint(world, new Vector3(world[0, 0], world[1, 0], world[2, 0]));
        Vector3 left = Matrix4.MultiplyPoint(world, new Vector3(-world[0, 0], -world[1, 0], -world[2, 0]));
        Vector3 up = Matrix4.MultiplyPoint(world, new Vector3(world[0, 1], world[1, 1], world[2, 1]));

        Plane cameraPlane = Plane.ComputePlane(right, left, up);
        MathAssert.Vector(new Vector3(0, 0, -1), cameraPlane.n, Tol, "the normal faces the view direction −Z");
        Assert.That(Plane.HalfSpace(cameraPlane, Vector3.Zero), Is.EqualTo(10f).Within(Tol), "origin 10 in front: drawn");
        Assert.That(Plane.HalfSpace(cameraPlane, new Vector3(0, 0, -5)), Is.EqualTo(15f).Within(Tol));
        Assert.That(Plane.HalfSpace(cameraPlane, new Vector3(0, 0, 15)), Is.EqualTo(-5f).Within(Tol), "behind: culled");

        // The book: ComputePlane(left, right, up) (normal +Z, backwards) with d = Dot(n, a), tested with
        // Dot(n, v) + d. The two mistakes cancel for the origin only.
        Vector3 nBack = Vector3.Normalize(Vector3.Cross(right - left, up - left));
        float dBook = Vector3.Dot(nBack, left);
        float Book(Vector3 v) => Vector3.Dot(nBack, v) + dBook;
        Assert.That(Book(Vector3.Zero), Is.EqualTo(10f).Within(Tol), "book right at the origin");
        Assert.That(Book(new Vector3(0, 0, -5)), Is.EqualTo(5f).Within(Tol), "book wrong in front: 5, not 15");
        Assert.That(Book(new Vector3(0, 0, 15)), Is.EqualTo(25f).Within(Tol), "book keeps a point behind the camera");
    }

    static Matrix4 CameraViewProjection()
    {
        Matrix4 world = Matrix4.Translate(CameraPosition) * (Matrix4.XRotation(0) * Matrix4.YRotation(0));
        return Matrix4.Perspective(60.0f, 4f / 3f, 0.01f, 1000.0f) * Matrix4.Inverse(world);
    }

    [Test]
    public void CameraChapterFrustumValues()
    {
        Matrix4 mv = CameraViewProjection();
        Plane[] frustum = Frustum.ExtractPlanes(mv);
        var normalised = new Frustum(mv);
        foreach (var (point, inside, why) in new[]
                 {
                     (Vector3.Zero, true, "the origin (Suzanne)"),
                     (new Vector3(0, 0, 11), false, "behind the camera"),
                     (new Vector3(100, 0, 0), false, "far outside left/right"),
                     (new Vector3(0, 0, -995), false, "beyond the far plane (1005 away)"),
                     (new Vector3(0, 0, -985), true, "just inside the far plane (995 away)"),
                     (new Vector3(0, 0, 9.995f), false, "nearer than 0.01"),
                     (new Vector3(0, 5.5f, 0), true, "inside the top: tan 30° · 10 = 5.77"),
                     (new Vector3(0, 6f, 0), false, "above the top"),
                     (new Vector3(7.5f, 0, 0), true, "inside the right: 5.77 · 4/3 = 7.70"),
                     (new Vector3(-7.9f, 0, 0), false, "left of the left plane"),
                 })
        {
            Assert.That(Frustum.PointInFrustum(frustum, point), Is.EqualTo(inside), $"book planes: {why} {point}");
            Assert.That(normalised.ContainsPoint(point), Is.EqualTo(inside), $"normalised planes: {why} {point}");
        }
    }

    [Test]
    public void ExtractedPlanesAreTheNamedSidesWithInwardNormals()
    {
        // Camera at the origin looking down −Z, 90° square frustum, near 1, far 100.
        var f = new Frustum(Matrix4.Perspective(90, 1, 1, 100), new Matrix4());
        float h = MathF.Sqrt(0.5f);
        MathAssert.Vector(new Vector3(h, 0, -h), f.Planes[Frustum.Left].n, Tol, "left plane x = z, normal towards +x");
        MathAssert.Vector(new Vector3(-h, 0, -h), f.Planes[Frustum.Right].n, Tol, "right");
        MathAssert.Vector(new Vector3(0, h, -h), f.Planes[Frustum.Bottom].n, Tol, "bottom");
        MathAssert.Vector(new Vector3(0, -h, -h), f.Planes[Frustum.Top].n, Tol, "top");
        MathAssert.Vector(new Vector3(0, 0, -1), f.Planes[Frustum.Near].n, Tol, "near");
        Assert.That(f.Planes[Frustum.Near].d, Is.EqualTo(-1f).Within(1e-4f), "near at z = −1");
        MathAssert.Vector(new Vector3(0, 0, 1), f.Planes[Frustum.Far].n, Tol, "far");
        Assert.That(f.Planes[Frustum.Far].d, Is.EqualTo(100f).Within(1e-2f), "far at z = −100");
    }

    [Test]
    public void SphereTestUsesTrueDistances()
    {
        var f = new Frustum(Matrix4.Perspective(90, 1, 1, 100), new Matrix4());
        // (−20, 0, −10) is (−20 + 10)/√2 = −7.071 from the left plane and inside all the others by more than that.
        var center = new Vector3(-20, 0, -10);
        Assert.That(f.ContainsPoint(center), Is.False);
        Assert.That(f.ContainsSphere(center, 7.0f), Is.False, "radius 7 does not reach the left plane");
        Assert.That(f.ContainsSphere(center, 7.2f), Is.True, "radius 7.2 pokes through it");
        Assert.That(f.ContainsSphere(new Vector3(0, 0, -101.5f), 1f), Is.False, "beyond far by more than its radius");
        Assert.That(f.ContainsSphere(new Vector3(0, 0, -100.5f), 1f), Is.True, "straddling the far plane");
        Assert.Throws<ArgumentOutOfRangeException>(() => f.ContainsSphere(center, -1f));
    }

    [Test]
    public void FrustumContainsExactlyThePointsThatProjectInsideNdc()
    {
        var random = new Random(1583);
        int inside = 0, outside = 0;
        for (int camera = 0; camera < 40; camera++)
        {
            Matrix4 view = Matrix4.LookAt(random.NextVector(20f) + new Vector3(0, 0, 30), random.NextVector(5f), new Vector3(0, 1, 0));
            float near = random.Range(0.05f, 2f);
            Matrix4 projection = camera % 4 == 3
                ? Matrix4.Ortho(-random.Range(1, 20), random.Range(1, 20), -random.Range(1, 20), random.Range(1, 20), -random.Range(0, 20), random.Range(10, 80))
                : Matrix4.Perspective(random.Range(20f, 120f), random.Range(0.5f, 2.5f), near, near + random.Range(20f, 80f));
            Matrix4 viewProjection = projection * view;
            Matrix4 unproject = Matrix4.Inverse(viewProjection);
            var frustum = new Frustum(viewProjection);
            Plane[] bookPlanes = Frustum.ExtractPlanes(viewProjection);

            for (int i = 0; i < 500; i++)
            {
                // Half the points come from NDC just around the cube, half from anywhere around the camera.
                Vector3 p = i % 2 == 0
                    ? Matrix4.MultiplyPoint(unproject, new Vector3(random.Range(-1.3f, 1.3f), random.Range(-1.3f, 1.3f), random.Range(-1.3f, 1.3f)))
                    : random.NextVector(60f);
                Vector4 clip = viewProjection * new Vector4(p, 1f);
                float margin = Min(clip.W - clip.X, clip.W + clip.X, clip.W - clip.Y, clip.W + clip.Y, clip.W - clip.Z, clip.W + clip.Z);
                if (MathF.Abs(margin) < 1e-3f * (1f + MathF.Abs(clip.W))) continue; // too close to call in float
                bool expected = margin > 0f;
                Assert.That(frustum.ContainsPoint(p), Is.EqualTo(expected), $"camera {camera}, point {p}, clip {clip}");
                Assert.That(Frustum.PointInFrustum(bookPlanes, p), Is.EqualTo(expected), $"book planes, camera {camera}, point {p}");
                Assert.That(frustum.ContainsSphere(p, 0f), Is.EqualTo(expected), "a sphere of radius 0 is a point");
                if (expected) inside++; else outside++;
            }
        }
        Assert.That(inside, Is.GreaterThan(3000), "enough points inside to mean something");
        Assert.That(outside, Is.GreaterThan(3000), "enough points outside to mean something");
    }

    [Test]
    public void FrustumOfProjectionViewModelIsInTheModelsLocalSpace()
    {
        var random = new Random(1587);
        Matrix4 projection = Matrix4.Perspective(60, 4f / 3f, 0.1f, 100f);
        Matrix4 view = Matrix4.LookAt(new Vector3(10, 5, 15), Vector3.Zero, Vector3.UnitY);
        var world = new Frustum(projection, view);
        for (int i = 0; i < 20; i++)
        {
            Matrix4 model = random.NextModel();
            var local = new Frustum(projection * view * model);
            for (int k = 0; k < 200; k++)
            {
                Vector3 p = random.NextVector(10f);
                Vector3 q = Matrix4.MultiplyPoint(model, p);
                if (world.Planes.Any(plane => MathF.Abs(Plane.HalfSpace(plane, q)) < 1e-3f)) continue;
                Assert.That(local.ContainsPoint(p), Is.EqualTo(world.ContainsPoint(q)), $"local {p} / world {q}");
            }
        }
    }

    static float Min(params float[] values) => values.Min();
}
