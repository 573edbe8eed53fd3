using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>A point or direction for the Normals section's <c>GetNormal</c>.</summary>
public readonly record struct Vec3(float X, float Y, float Z)
{
    public static Vec3 operator -(Vec3 a, Vec3 b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);

    public static Vec3 Cross(Vec3 a, Vec3 b) => new(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);

    public static Vec3 Normalize(Vec3 v)
    {
        float len = MathF.Sqrt(v.X * v.X + v.Y * v.Y + v.Z * v.Z);
        return new(v.X / len, v.Y / len, v.Z / len);
    }
}

/// <summary>Three corners, counter-clockwise seen from the front.</summary>
public readonly record struct Triangle(Vec3 p1, Vec3 p2, Vec3 p3);

/// <summary>
/// 1.6.8 Normals: the same shapes with face normals (flat) and with vertex normals (soft), lit by one white
/// directional light. From the left on screen: a cube with one normal per face, the same cube with each
/// corner's normal pointing away from its centre (the averaged normal), a sphere whose triangles get the
/// normal <see cref="GetNormal"/> computes from their edges, and the smooth sphere.
/// </summary>
public sealed class NormalsDemo : Game
{
    /// <summary>The book's face normal: the cross product of two edges, normalised; it points out of the
    /// side from which the corners run counter-clockwise.</summary>
    public static Vec3 GetNormal(Triangle tri)
    {
        Vec3 v1 = tri.p2 - tri.p1;
        Vec3 v2 = tri.p3 - tri.p1;
        Vec3 cross = Vec3.Cross(v1, v2);
        Vec3 norm = Vec3.Normalize(cross);
        return norm;
    }

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { -1f, 2f, 3f, 0f });
        GL.Enable(EnableCap.ColorMaterial);
        GL.ColorMaterial(MaterialFace.FrontAndBack, ColorMaterialParameter.AmbientAndDiffuse);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        View.LoadPerspective(60.0f, (float)width / height, 0.01f, 1000.0f);
    }

    public override void Render()
    {
        View.LoadLookAt((0, 2.5f, 7), (0, 0, 0), (0, 1, 0));
        GL.Color3(0.7f, 0.7f, 0.75f);

        Place(-3.3f, 30, () => Draw(Primitives.CubeTriangles(), FaceNormal));
        Place(-1.1f, 30, () => Draw(Primitives.CubeTriangles(), CornerNormal));
        Place(1.1f, 0, () => Draw(Primitives.SphereTriangles(1), FaceNormal));
        Place(3.3f, 0, () => Draw(Primitives.SphereTriangles(1), CornerNormal));
    }

    static void Place(float x, float angle, Action draw)
    {
        GL.PushMatrix();
        GL.Translate(x, 0f, 0f);
        GL.Rotate(angle, 0f, 1f, 0f);
        GL.Rotate(angle * 0.7f, 1f, 0f, 0f);
        GL.Scale(0.9f, 0.9f, 0.9f);
        draw();
        GL.PopMatrix();
    }

    static Vec3 FaceNormal(Triangle tri, Vec3 corner) => GetNormal(tri);

    static Vec3 CornerNormal(Triangle tri, Vec3 corner) => Vec3.Normalize(corner);

    /// <summary>Draws a triangle list with the normal <paramref name="normal"/> gives each corner.</summary>
    static void Draw(IReadOnlyList<PrimitiveVertex> vertices, Func<Triangle, Vec3, Vec3> normal)
    {
        GL.Begin(PrimitiveType.Triangles);
        for (int i = 0; i < vertices.Count; i += 3)
        {
            var tri = new Triangle(At(vertices[i]), At(vertices[i + 1]), At(vertices[i + 2]));
            foreach (var corner in new[] { tri.p1, tri.p2, tri.p3 })
            {
                var n = normal(tri, corner);
                GL.Normal3(n.X, n.Y, n.Z);
                GL.Vertex3(corner.X, corner.Y, corner.Z);
            }
        }
        GL.End();
    }

    static Vec3 At(PrimitiveVertex v) => new(v.X, v.Y, v.Z);
}
