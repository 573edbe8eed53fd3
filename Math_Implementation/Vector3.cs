using System.Globalization;

namespace Math_Implementation;

/// <summary>
/// A 3-component vector (a point or a direction). A value type, so copying a vector never aliases it
/// (the camera code does <c>CameraPosition += forward * speed</c>).
/// </summary>
public struct Vector3 : IEquatable<Vector3>
{
    public float X;
    public float Y;
    public float Z;

    public Vector3(float x, float y, float z)
    {
        X = x;
        Y = y;
        Z = z;
    }

    public static Vector3 Zero => new(0f, 0f, 0f);
    public static Vector3 One => new(1f, 1f, 1f);
    public static Vector3 UnitX => new(1f, 0f, 0f);
    public static Vector3 UnitY => new(0f, 1f, 0f);
    public static Vector3 UnitZ => new(0f, 0f, 1f);

    /// <summary>Euclidean length |v|.</summary>
    public readonly float Length => MathF.Sqrt(LengthSquared);

    /// <summary>|v|², cheaper than <see cref="Length"/> when only comparing.</summary>
    public readonly float LengthSquared => X * X + Y * Y + Z * Z;

    public static float Dot(Vector3 a, Vector3 b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;

    /// <summary>Right-handed cross product: Cross(UnitX, UnitY) = UnitZ.</summary>
    public static Vector3 Cross(Vector3 a, Vector3 b) =>
        new(a.Y * b.Z - a.Z * b.Y,
            a.Z * b.X - a.X * b.Z,
            a.X * b.Y - a.Y * b.X);

    /// <summary>The unit vector along <paramref name="v"/>; a zero vector has no direction and is refused.</summary>
    public static Vector3 Normalize(Vector3 v)
    {
        float length = v.Length;
        if (!(length > 0f) || float.IsInfinity(length))
            throw new ArgumentException($"cannot normalise the vector {v}: its length is {length}", nameof(v));
        return v / length;
    }

    /// <summary>Normalises this vector in place (as in the book's lighting code, <c>redPosition.Normalize()</c>).</summary>
    public void Normalize()
    {
        float length = Length;
        if (!(length > 0f) || float.IsInfinity(length))
            throw new InvalidOperationException($"cannot normalise the vector {this}: its length is {length}");
        X /= length;
        Y /= length;
        Z /= length;
    }

    public static float Distance(Vector3 a, Vector3 b) => (a - b).Length;

    public static Vector3 operator +(Vector3 a, Vector3 b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);
    public static Vector3 operator -(Vector3 a, Vector3 b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);
    public static Vector3 operator -(Vector3 v) => new(-v.X, -v.Y, -v.Z);
    public static Vector3 operator *(Vector3 v, float s) => new(v.X * s, v.Y * s, v.Z * s);
    public static Vector3 operator *(float s, Vector3 v) => new(v.X * s, v.Y * s, v.Z * s);
    public static Vector3 operator /(Vector3 v, float s) => new(v.X / s, v.Y / s, v.Z / s);

    public static bool operator ==(Vector3 a, Vector3 b) => a.Equals(b);
    public static bool operator !=(Vector3 a, Vector3 b) => !a.Equals(b);
    public readonly bool Equals(Vector3 other) => X == other.X && Y == other.Y && Z == other.Z;
    public override readonly bool Equals(object? obj) => obj is Vector3 other && Equals(other);
    public override readonly int GetHashCode() => HashCode.Combine(X, Y, Z);

    public override readonly string ToString() =>
        string.Create(CultureInfo.InvariantCulture, $"({X}, {Y}, {Z})");
}
