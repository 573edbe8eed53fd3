using System.Runtime.InteropServices;
using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C10_Optimization;

/// <summary>
/// 1.10.1.4 Pinning and Pointers and 1.10.1.5 DrawArrays: the same coloured cube, without indices —
/// 36 vertices (every triangle corner written out) in one array of <see cref="Vertex"/> structs, with
/// position and colour interleaved (stride 6 floats), pinned with <c>fixed</c> and drawn with one
/// <c>GL.DrawArrays</c>.
/// </summary>
public class DrawArraysExample : Game
{
    /// <summary>One interleaved vertex, 6 * sizeof(float) bytes: blittable, so it can be pinned.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct Vertex
    {
        public Vector3 Position;
        public Vector3 Color;
    }

    Vertex[] vertices = null!;

    public override void Initialize()
    {
        // Unrolling the indexed cube shows what DrawElements saves: 36 vertices sent instead of 8.
        var indices = DrawElementsExample.CubeIndices;
        vertices = new Vertex[indices.Length];
        for (int i = 0; i < indices.Length; ++i)
        {
            int c = (int)indices[i] * 3;
            var v = DrawElementsExample.CubeVertices;
            var k = DrawElementsExample.CubeColors;
            vertices[i].Position = new Vector3(v[c], v[c + 1], v[c + 2]);
            vertices[i].Color = new Vector3(k[c], k[c + 1], k[c + 2]);
        }
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        float aspect = (float)width / (float)height;
        Matrix4 perspective = Matrix4.Perspective(60.0f, aspect, 0.01f, 1000.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override unsafe void Render()
    {
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(-7.0f, 5.0f, -7.0f), new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        GL.Disable(EnableCap.DepthTest);
        new Grid(true).Render();
        GL.Enable(EnableCap.DepthTest);

        GL.EnableClientState(ArrayCap.VertexArray);
        GL.EnableClientState(ArrayCap.ColorArray);

        int stride = sizeof(Vertex); // 6 * sizeof(float)
        fixed (Vertex* p = vertices)
        {
            // Pointer arithmetic on a float* counts floats, not bytes: the colour starts 3 floats in.
            float* pvertices = (float*)p;
            GL.VertexPointer(3, VertexPointerType.Float, stride, (IntPtr)pvertices);
            GL.ColorPointer(3, ColorPointerType.Float, stride, (IntPtr)(pvertices + 3));
            // The count is in vertices, not triangles.
            GL.DrawArrays(PrimitiveType.Triangles, 0, vertices.Length);
        }

        GL.DisableClientState(ArrayCap.ColorArray);
        GL.DisableClientState(ArrayCap.VertexArray);
    }
}
