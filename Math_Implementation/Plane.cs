using System.Globalization;

namespace Math_Implementation;

/// <summary>
/// A plane as normal <see cref="n"/> and offset <see cref="d"/>: the points x on it satisfy
/// <c>Dot(n, x) + d = 0</c>. <see cref="HalfSpace"/> returns <c>Dot(n, v) + d</c>: positive in front (the side
/// the normal points to), zero on the plane, negative behind; it is the signed distance when n is unit length.
/// <para>Book fix (1.10.5): the book's comment and <c>ComputePlane</c> use <c>Dot(n, x) = d</c> while its
/// <c>HalfSpace</c> solution and the frustum extraction use <c>Dot(n, x) + d = 0</c>. We use the second
/// everywhere, so <c>ComputePlane</c> stores <c>d = -Dot(n, a)</c>.</para>
/// </summary>
public class Plane
{
    /// <summary>Plane normal (not necessarily unit length for extracted frustum planes).</summary>
    public Vector3 n;

    /// <summary>Offset: Dot(n, x) + d = 0 on the plane, so d = −Dot(n, p) for any point p on it.</summary>
    public float d;

    /// <summary>A degenerate plane (n = 0); the book allocates these and then overwrites them.</summary>
    public Plane() { }

    /// <summary>The plane Dot(<paramref name="normal"/>, x) + <paramref name="d"/> = 0. With a unit normal,
    /// −d is the plane's distance from the origin along the normal.</summary>
    public Plane(Vector3 normal, float d)
    {
        n = normal;
        this.d = d;
    }

    /// <summary>
    /// The plane through three points. The normal is <c>Normalize(Cross(b - a, c - a))</c>, so it faces the side
    /// from which a → b → c runs counter-clockwise. Collinear points span no plane and are refused.
    /// </summary>
    public static Plane ComputePlane(Vector3 a, Vector3 b, Vector3 c)
    {
        Vector3 cross = Vector3.Cross(b - a, c - a);
        if (!(cross.Length > 0f))
            throw new ArgumentException($"ComputePlane: the points {a}, {b}, {c} are collinear and span no plane");
        Vector3 normal = Vector3.Normalize(cross);
        return new Plane(normal, -Vector3.Dot(normal, a));
    }

    /// <summary>The plane through <paramref name="point"/> with the given normal (normalised).</summary>
    public static Plane FromPointAndNormal(Vector3 point, Vector3 normal)
    {
        Vector3 unit = Vector3.Normalize(normal);
        return new Plane(unit, -Vector3.Dot(unit, point));
    }

    /// <summary>(X, Y, Z) → n, W → d, as written: used for rows of a projection·view matrix.</summary>
    public static Plane FromNumbers(Vector4 numbers) => new(numbers.Xyz, numbers.W);

    /// <summary>The plane equation Dot(p.n, v) + p.d: &gt; 0 in front, 0 on, &lt; 0 behind.</summary>
    public static float HalfSpace(Plane p, Vector3 v)
    {
        ArgumentNullException.ThrowIfNull(p);
        return Vector3.Dot(p.n, v) + p.d;
    }

    /// <summary>
    /// The book's "alternate representation", a normal and any point on the plane, with its sign fixed:
    /// Dot(normal, v − pointOnPlane) (the book subtracts the other way round and gets the opposite sign).
    /// </summary>
    public static float HalfSpace(Vector3 normal, Vector3 pointOnPlane, Vector3 v) =>
        Vector3.Dot(normal, v - pointOnPlane);

    /// <summary>The same plane scaled so that |n| = 1; <see cref="HalfSpace"/> then gives true distances.</summary>
    public static Plane Normalize(Plane p)
    {
        ArgumentNullException.ThrowIfNull(p);
        float length = p.n.Length;
        if (!(length > 0f))
            throw new ArgumentException("cannot normalise a plane whose normal is zero", nameof(p));
        return new Plane(p.n / length, p.d / length);
    }

    /// <summary>The signed Euclidean distance from the plane to <paramref name="v"/> (any normal length).</summary>
    public float SignedDistance(Vector3 v)
    {
        float length = n.Length;
        if (!(length > 0f))
            throw new InvalidOperationException("a plane whose normal is zero has no distances");
        return HalfSpace(this, v) / length;
    }

    /// <summary>The halfspace test: on or in front of the plane.</summary>
    public bool InFront(Vector3 v) => HalfSpace(this, v) >= 0f;

    public override string ToString() => string.Create(CultureInfo.InvariantCulture, $"Plane(n = {n}, d = {d})");
}
