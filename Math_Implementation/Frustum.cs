namespace Math_Implementation;

/// <summary>
/// The six planes of a view frustum, extracted from projection · view (Gribb–Hartmann, column vectors): a
/// world point p is inside exactly when its clip coordinates c = (P·V)·(p, 1) satisfy −c.w ≤ c.x, c.y, c.z ≤ c.w,
/// i.e. when row4 ± rowK has a non-negative dot product with (p, 1). Normals point inward.
/// The book names the matrix "modelview" and <c>mp</c>; it is the viewProjection <c>mv = perspective * view</c>.
/// </summary>
public class Frustum
{
    public const int Left = 0, Right = 1, Bottom = 2, Top = 3, Near = 4, Far = 5;

    /// <summary>Left, Right, Bottom, Top, Near, Far — normalised, so <see cref="Plane.HalfSpace"/> gives distances.</summary>
    public readonly Plane[] Planes;

    /// <summary>The frustum of a camera with this projection · view (world space), or of projection · view ·
    /// model (that model's local space).</summary>
    public Frustum(Matrix4 viewProjection)
    {
        Plane[] raw = ExtractPlanes(viewProjection);
        Planes = new Plane[6];
        for (int i = 0; i < 6; i++) Planes[i] = Plane.Normalize(raw[i]);
    }

    public Frustum(Matrix4 projection, Matrix4 view) : this(projection * view) { }

    /// <summary>
    /// The book's extraction: rowK = row K−1 of <paramref name="viewProjection"/>; planes row4+row1 (left),
    /// row4−row1 (right), row4+row2 (bottom), row4−row2 (top), row4+row3 (near), row4−row3 (far), each made
    /// with <see cref="Plane.FromNumbers"/>. Not normalised (fine for sign tests).
    /// </summary>
    public static Plane[] ExtractPlanes(Matrix4 viewProjection)
    {
        ArgumentNullException.ThrowIfNull(viewProjection);
        Matrix4 mv = viewProjection;
        Vector4 row1 = new(mv[0, 0], mv[0, 1], mv[0, 2], mv[0, 3]);
        Vector4 row2 = new(mv[1, 0], mv[1, 1], mv[1, 2], mv[1, 3]);
        Vector4 row3 = new(mv[2, 0], mv[2, 1], mv[2, 2], mv[2, 3]);
        Vector4 row4 = new(mv[3, 0], mv[3, 1], mv[3, 2], mv[3, 3]);
        return
        [
            Plane.FromNumbers(row4 + row1),
            Plane.FromNumbers(row4 - row1),
            Plane.FromNumbers(row4 + row2),
            Plane.FromNumbers(row4 - row2),
            Plane.FromNumbers(row4 + row3),
            Plane.FromNumbers(row4 - row3),
        ];
    }

    /// <summary>The book's point test: false as soon as the point is behind any plane.</summary>
    public static bool PointInFrustum(Plane[] frustum, Vector3 point)
    {
        ArgumentNullException.ThrowIfNull(frustum);
        foreach (Plane plane in frustum)
            if (Plane.HalfSpace(plane, point) < 0f) return false;
        return true;
    }

    /// <summary>True when the point is inside or on the boundary.</summary>
    public bool ContainsPoint(Vector3 point) => PointInFrustum(Planes, point);

    /// <summary>
    /// Conservative sphere test: false only when the sphere lies entirely behind some plane. A sphere near a
    /// frustum corner can be outside all of it and still pass; that only means drawing something unseen.
    /// </summary>
    public bool ContainsSphere(Vector3 center, float radius)
    {
        if (!(radius >= 0f)) throw new ArgumentOutOfRangeException(nameof(radius), radius, "a sphere radius must be >= 0");
        foreach (Plane plane in Planes)
            if (Plane.HalfSpace(plane, center) < -radius) return false;
        return true;
    }
}
