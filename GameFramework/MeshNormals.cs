namespace GameFramework;

/// <summary>
/// Normals computed from the geometry of a flattened triangle list (three corners per triangle, x, y, z each, as
/// <see cref="ObjMesh.Positions"/> holds them), for files that give none. Not part of the book's loader: the book's
/// <c>OBJModel</c> draws the normals a file has, and the 1.10 test scene keeps it so; the OBJ viewer uses
/// <see cref="Smooth"/> so that any file shows its shape shaded, and <see cref="ObjLoader"/> uses
/// <see cref="Face"/> only for the corners a file of mixed face forms leaves without a normal.
/// A triangle's front is the side from which its corners run counter-clockwise (OpenGL's default).
/// </summary>
public static class MeshNormals
{
    /// <summary>A crease angle that keeps a box's 90° edges sharp and smooths the facets of a sphere of 12 segments or more,
    /// Blender's "smooth by angle" default.</summary>
    public const float DefaultCreaseDegrees = 30.0f;

    /// <summary>Corners at one position shared by more triangles than this keep their face normals: the search is
    /// quadratic in a group's size, and a point shared by hundreds of triangles (the tip of a fine cone, a broken
    /// file) is a point where no one normal is right anyway. A sphere's pole of 128 segments is still smoothed.</summary>
    const int MaxSharing = 128;

    /// <summary>The unit normal of triangle <paramref name="triangle"/> by its winding, computed in double (any finite
    /// coordinates, 1e-30 or 1e38, give a unit vector); zero for a triangle without area.</summary>
    public static (float X, float Y, float Z) Face(ReadOnlySpan<float> positions, int triangle)
    {
        var (x, y, z) = Cross(positions, triangle * 9);
        double length = Math.Sqrt(x * x + y * y + z * z);
        if (!(length > 0) || !double.IsFinite(length)) return (0, 0, 0);
        return ((float)(x / length), (float)(y / length), (float)(z / length));
    }

    /// <summary>
    /// One normal per corner (x, y, z, the layout of <see cref="ObjMesh.Normals"/>): at each corner the mean of the
    /// face normals of the triangles that meet at the same position and whose faces turn by at most
    /// <paramref name="creaseDegrees"/> from this corner's face, weighted by their angle at that corner (so the
    /// result does not depend on how a surface is cut into triangles). Sharper edges stay sharp: a box keeps six flat
    /// faces, a sphere turns smooth. A corner of a triangle without area gets a zero normal (the triangle covers no pixel).
    /// </summary>
    public static float[] Smooth(ReadOnlySpan<float> positions, float creaseDegrees = DefaultCreaseDegrees)
    {
        int triangles = positions.Length / 9, corners = triangles * 3;
        var normals = new float[corners * 3];
        var faces = new (float X, float Y, float Z)[triangles];
        var weights = new float[corners];
        for (int t = 0; t < triangles; t++)
        {
            faces[t] = Face(positions, t);
            for (int k = 0; k < 3; k++) weights[t * 3 + k] = CornerAngle(positions, t, k);
        }

        // Corners grouped by position (exact: a vertex the file shares, or repeats at the same coordinates, is one
        // point), as chains through `next`; corners of triangles without area join no group (they add no direction,
        // and a UV sphere's poles are full of them).
        var groups = new Dictionary<(float, float, float), int>(corners / 4);
        var next = new int[corners];
        var head = new List<int>(corners / 4);
        var size = new List<int>(corners / 4);
        for (int c = 0; c < corners; c++)
        {
            next[c] = -1;
            if (faces[c / 3] == (0, 0, 0)) continue;
            var key = (positions[c * 3], positions[c * 3 + 1], positions[c * 3 + 2]);
            if (!groups.TryGetValue(key, out int g))
            {
                g = head.Count;
                groups.Add(key, g);
                head.Add(-1);
                size.Add(0);
            }
            next[c] = head[g];
            head[g] = c;
            size[g]++;
        }

        float cosCrease = MathF.Cos(Math.Clamp(creaseDegrees, 0, 180) * MathF.PI / 180);
        for (int g = 0; g < head.Count; g++)
            for (int c = head[g]; c >= 0; c = next[c])
            {
                var own = faces[c / 3];
                double x = 0, y = 0, z = 0;
                if (size[g] <= MaxSharing)
                    for (int o = head[g]; o >= 0; o = next[o])
                    {
                        var other = faces[o / 3];
                        if (own.X * other.X + own.Y * other.Y + own.Z * other.Z < cosCrease) continue;
                        x += other.X * weights[o];
                        y += other.Y * weights[o];
                        z += other.Z * weights[o];
                    }
                double length = Math.Sqrt(x * x + y * y + z * z);
                var n = length > 0 ? ((float)(x / length), (float)(y / length), (float)(z / length)) : own;
                (normals[c * 3], normals[c * 3 + 1], normals[c * 3 + 2]) = n;
            }
        return normals;
    }

    /// <summary>(b − a) × (c − a) of the triangle starting at float <paramref name="at"/>, in double.</summary>
    static (double X, double Y, double Z) Cross(ReadOnlySpan<float> p, int at)
    {
        double ux = (double)p[at + 3] - p[at], uy = (double)p[at + 4] - p[at + 1], uz = (double)p[at + 5] - p[at + 2];
        double vx = (double)p[at + 6] - p[at], vy = (double)p[at + 7] - p[at + 1], vz = (double)p[at + 8] - p[at + 2];
        return (uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
    }

    /// <summary>The triangle's angle at corner <paramref name="k"/> in radians (0 where an edge has no length).</summary>
    static float CornerAngle(ReadOnlySpan<float> p, int triangle, int k)
    {
        int a = triangle * 9 + k * 3, b = triangle * 9 + (k + 1) % 3 * 3, c = triangle * 9 + (k + 2) % 3 * 3;
        double ux = (double)p[b] - p[a], uy = (double)p[b + 1] - p[a + 1], uz = (double)p[b + 2] - p[a + 2];
        double vx = (double)p[c] - p[a], vy = (double)p[c + 1] - p[a + 1], vz = (double)p[c + 2] - p[a + 2];
        double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
        double angle = Math.Atan2(Math.Sqrt(cx * cx + cy * cy + cz * cz), ux * vx + uy * vy + uz * vz);
        return double.IsFinite(angle) ? (float)angle : 0;
    }
}
