using Math_Implementation;
using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>Three corners, counter-clockwise seen from the front.</summary>
public readonly record struct Triangle(Vector3 p1, Vector3 p2, Vector3 p3);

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
    public static Vector3 GetNormal(Triangle tri)
    {
        Vector3 v1 = tri.p2 - tri.p1;
        Vector3 v2 = tri.p3 - tri.p1;
        Vector3 cross = Vector3.Cross(v1, v2);
        Vector3 norm = Vector3.Normalize(cross);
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
        // The shapes are drawn at 0.9 scale, and GL.Scale scales normals too (by 1/0.9 here): the section's
        // GL.Enable(Normalize) makes them unit length again after the modelview, at some cost per vertex.
        GL.Enable(EnableCap.Normalize);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height); // the host has set the viewport to the whole window
        float aspect = (float)width / height;
        GL.MatrixMode(MatrixMode.Projection);
        Matrix4 perspective = Matrix4.Perspective(60.0f, aspect, 0.01f, 1000.0f);
        GL.LoadMatrix(perspective.OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Render()
    {
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(0, 2.5f, 7), new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);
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

    static Vector3 FaceNormal(Triangle tri, Vector3 corner) => GetNormal(tri);

    static Vector3 CornerNormal(Triangle tri, Vector3 corner) => Vector3.Normalize(corner);

    /// <summary>Draws a triangle list with the normal <paramref name="normal"/> gives each corner.</summary>
    static void Draw(IReadOnlyList<PrimitiveVertex> vertices, Func<Triangle, Vector3, Vector3> normal)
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

    static Vector3 At(PrimitiveVertex v) => new(v.X, v.Y, v.Z);
}
