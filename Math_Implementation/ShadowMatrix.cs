namespace Math_Implementation;

/// <summary>
/// The planar projected shadow matrix the book leaves out (1.11.8, "OpenGL Game Programming covers how to
/// derive it"): for a plane P = (a, b, c, d) (points with a·x + b·y + c·z + d = 0) and a light
/// L = (x, y, z, w), w = 1 for a point light and w = 0 for a directional light (pointing towards the light,
/// as <c>GL.Light(Position)</c> takes it),
/// <code>M = (P·L)·I − L ⊗ P,   M[i, j] = (P·L)·δij − L[i]·P[j]</code>
/// M·X = (P·L)·X − (P·X)·L is a point on the line through L and X, and P·(M·X) = (P·L)(P·X) − (P·X)(P·L) = 0:
/// it is on the plane. Multiplied onto the modelview, it flattens any geometry onto the plane along the
/// light's rays.
/// </summary>
public static class ShadowMatrix
{
    /// <summary>M = (P·L)·I − L ⊗ P. A point light on the plane (P·L = 0) sends every shadow to infinity.</summary>
    public static Matrix4 Project(Vector4 plane, Vector4 light)
    {
        float[] p = [plane.X, plane.Y, plane.Z, plane.W];
        float[] l = [light.X, light.Y, light.Z, light.W];
        float dot = Vector4.Dot(plane, light);
        var m = new float[16];
        for (int row = 0; row < 4; row++)
            for (int col = 0; col < 4; col++)
                m[row * 4 + col] = (row == col ? dot : 0f) - l[row] * p[col];
        return new Matrix4(m);
    }

    /// <summary>The same for a <see cref="Plane"/> (n·x + d = 0).</summary>
    public static Matrix4 Project(Plane plane, Vector4 light)
    {
        ArgumentNullException.ThrowIfNull(plane);
        return Project(new Vector4(plane.n, plane.d), light);
    }

    /// <summary>Where the shadow of <paramref name="point"/> falls on the plane (M·X divided by its w).</summary>
    public static Vector3 ShadowOf(Plane plane, Vector4 light, Vector3 point)
    {
        Vector4 s = Matrix4.Transform(Project(plane, light), new Vector4(point, 1f));
        return s.Xyz / s.W;
    }
}
