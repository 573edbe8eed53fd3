using System.Globalization;

namespace Math_Implementation;

/// <summary>
/// A 4-component (homogeneous) vector: a point has W = 1, a direction W = 0. Frustum extraction adds and
/// subtracts matrix rows held as Vector4s.
/// </summary>
public struct Vector4 : IEquatable<Vector4>
{
    public float X;
    public float Y;
    public float Z;
    public float W;

    public Vector4(float x, float y, float z, float w)
    {
        X = x;
        Y = y;
        Z = z;
        W = w;
    }

    /// <summary>(v.X, v.Y, v.Z, w): w = 1 for a point, 0 for a direction.</summary>
    public Vector4(Vector3 v, float w) : this(v.X, v.Y, v.Z, w) { }

    public static Vector4 Zero => new(0f, 0f, 0f, 0f);

    /// <summary>The first three components, without dividing by W.</summary>
    public readonly Vector3 Xyz => new(X, Y, Z);

    public readonly float Length => MathF.Sqrt(LengthSquared);
    public readonly float LengthSquared => X * X + Y * Y + Z * Z + W * W;

    public static float Dot(Vector4 a, Vector4 b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z + a.W * b.W;

    public static Vector4 Normalize(Vector4 v)
    {
        float length = v.Length;
        if (!(length > 0f) || float.IsInfinity(length))
            throw new ArgumentException($"cannot normalise the vector {v}: its length is {length}", nameof(v));
        return v / length;
    }

    public static Vector4 operator +(Vector4 a, Vector4 b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z, a.W + b.W);
    public static Vector4 operator -(Vector4 a, Vector4 b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z, a.W - b.W);
    public static Vector4 operator -(Vector4 v) => new(-v.X, -v.Y, -v.Z, -v.W);
    public static Vector4 operator *(Vector4 v, float s) => new(v.X * s, v.Y * s, v.Z * s, v.W * s);
    public static Vector4 operator *(float s, Vector4 v) => new(v.X * s, v.Y * s, v.Z * s, v.W * s);
    public static Vector4 operator /(Vector4 v, float s) => new(v.X / s, v.Y / s, v.Z / s, v.W / s);

    public static bool operator ==(Vector4 a, Vector4 b) => a.Equals(b);
    public static bool operator !=(Vector4 a, Vector4 b) => !a.Equals(b);
    public readonly bool Equals(Vector4 other) => X == other.X && Y == other.Y && Z == other.Z && W == other.W;
    public override readonly bool Equals(object? obj) => obj is Vector4 other && Equals(other);
    public override readonly int GetHashCode() => HashCode.Combine(X, Y, Z, W);

    public override readonly string ToString() =>
        string.Create(CultureInfo.InvariantCulture, $"({X}, {Y}, {Z}, {W})");
}
