using Math_Implementation;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.7 "a list of edge objects": a closed triangle mesh with shared corners and, for every edge, the two
/// triangles it joins. The silhouette is made of the edges whose two triangles disagree about facing a point
/// (the eye for an outline, the light for a shadow volume).
/// </summary>
public sealed class EdgeMesh
{
    /// <summary>The distinct corner positions.</summary>
    public Vector3[] Vertices { get; }
    /// <summary>Three vertex indices per triangle, counter-clockwise seen from outside.</summary>
    public int[] Triangles { get; }
    /// <summary>The outward unit normal of each triangle.</summary>
    public Vector3[] FaceNormals { get; }
    /// <summary>Each edge once: A → B as triangle <c>Left</c> runs it, <c>Right</c> the triangle running B → A.</summary>
    public (int A, int B, int Left, int Right)[] Edges { get; }

    public int TriangleCount => Triangles.Length / 3;

    /// <summary>Welds the corners of a flattened triangle list (x, y, z per corner, the OBJ loader's
    /// <c>Positions</c>) by exact position and pairs up the edges.</summary>
    /// <exception cref="ArgumentException">An edge does not have exactly two triangles: the mesh is not closed.</exception>
    public EdgeMesh(IReadOnlyList<float> positions, Matrix4? transform = null)
    {
        var index = new Dictionary<Vector3, int>();
        var vertices = new List<Vector3>();
        Triangles = new int[positions.Count / 3];
        for (int corner = 0; corner < Triangles.Length; corner++)
        {
            var p = new Vector3(positions[corner * 3], positions[corner * 3 + 1], positions[corner * 3 + 2]);
            if (!index.TryGetValue(p, out int i))
            {
                index[p] = i = vertices.Count;
                vertices.Add(p);
            }
            Triangles[corner] = i;
        }
        Vertices = transform == null ? vertices.ToArray() : vertices.Select(v => Matrix4.MultiplyPoint(transform, v)).ToArray();

        FaceNormals = new Vector3[TriangleCount];
        var open = new Dictionary<(int, int), int>();
        var edges = new List<(int, int, int, int)>();
        for (int t = 0; t < TriangleCount; t++)
        {
            Vector3 a = Vertices[Triangles[t * 3]], b = Vertices[Triangles[t * 3 + 1]], c = Vertices[Triangles[t * 3 + 2]];
            FaceNormals[t] = Vector3.Normalize(Vector3.Cross(b - a, c - a));
            for (int k = 0; k < 3; k++)
            {
                int from = Triangles[t * 3 + k], to = Triangles[t * 3 + (k + 1) % 3];
                // The neighbour runs the shared edge the other way round.
                if (open.Remove((to, from), out int left)) edges.Add((to, from, left, t));
                else if (!open.TryAdd((from, to), t))
                    throw new ArgumentException($"edge {from}-{to} belongs to more than two triangles");
            }
        }
        if (open.Count > 0)
            throw new ArgumentException($"the mesh is not closed: {open.Count} edge(s) have only one triangle");
        Edges = edges.ToArray();
    }

    /// <summary>Whether each triangle faces <paramref name="point"/>: its normal points to the point's side
    /// (for a directional light pass w = 0 and the direction towards the light).</summary>
    public bool[] FacesTowards(Vector4 point)
    {
        var facing = new bool[TriangleCount];
        for (int t = 0; t < facing.Length; t++)
        {
            Vector3 toPoint = point.W == 0 ? point.Xyz : point.Xyz - Vertices[Triangles[t * 3]];
            facing[t] = Vector3.Dot(FaceNormals[t], toPoint) > 0;
        }
        return facing;
    }

    /// <summary>The silhouette: edges between a facing and a non-facing triangle, each run the way its
    /// facing triangle runs it.</summary>
    public List<(int A, int B)> Silhouette(bool[] facing)
    {
        var result = new List<(int, int)>();
        foreach (var (a, b, left, right) in Edges)
        {
            if (facing[left] && !facing[right]) result.Add((a, b));
            else if (facing[right] && !facing[left]) result.Add((b, a));
        }
        return result;
    }
}
