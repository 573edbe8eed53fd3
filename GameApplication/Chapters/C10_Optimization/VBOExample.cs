using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C10_Optimization;

/// <summary>
/// 1.10.2.5 Review / 1.10.2.6 On Your Own: the DrawElements cube moved into GPU memory — one vertex
/// buffer (8 positions, then 8 colours) and one index buffer, filled once in Initialize, drawn with
/// offsets instead of pointers, deleted in Shutdown. It must look exactly like the vertex-array cube.
/// </summary>
public class VBOExample : Game
{
    // The exercise's four members: the grid, two buffer handles and a count. The grid is made once, in
    // Initialize, like the buffers: nothing is allocated per frame.
    protected Grid grid = null!;
    protected int vertexBuffer = -1;
    protected int indexBuffer = -1;
    protected int numIndices = 0;

    public override void Initialize()
    {
        grid = new Grid(true);
        // The arrays are local, as the book makes them: once the data is in GPU memory the CPU copies can go.
        // Consecutive layout: all 8 positions (24 floats), then all 8 colours (24 floats).
        float[] vertexData =
        [
            -1.0f, -1.0f, 1.0f,  // V1
            1.0f, -1.0f, 1.0f,   // V2
            1.0f, 1.0f, 1.0f,    // V3
            -1.0f, 1.0f, 1.0f,   // V4
            -1.0f, -1.0f, -1.0f, // V5
            1.0f, -1.0f, -1.0f,  // V6
            1.0f, 1.0f, -1.0f,   // V7
            -1.0f, 1.0f, -1.0f,  // V8
            1.0f, 0.0f, 0.0f,    // V1 red
            0.0f, 1.0f, 0.0f,    // V2 green
            0.0f, 0.0f, 1.0f,    // V3 blue
            1.0f, 1.0f, 1.0f,    // V4 white
            1.0f, 0.0f, 0.0f,    // V5 red
            0.0f, 1.0f, 0.0f,    // V6 green
            0.0f, 0.0f, 1.0f,    // V7 blue
            1.0f, 1.0f, 1.0f,    // V8 white
        ];
        uint[] indexData =
        [
            0, 1, 2, 2, 3, 0, // +Z
            1, 5, 6, 6, 2, 1, // +X
            7, 6, 5, 5, 4, 7, // -Z
            4, 0, 3, 3, 7, 4, // -X
            4, 5, 1, 1, 0, 4, // -Y
            3, 2, 6, 6, 7, 3, // +Y
        ];
        numIndices = indexData.Length;

        vertexBuffer = GL.GenBuffer();
        GL.BindBuffer(BufferTarget.ArrayBuffer, vertexBuffer);
        // The book's review passes DynamicDraw here; StaticDraw is the hint its own text gives for data that is
        // written once and drawn every frame, as this cube is. The hint only guides where the driver keeps the
        // buffer: the picture is the same either way.
        GL.BufferData(BufferTarget.ArrayBuffer, new IntPtr(vertexData.Length * sizeof(float)), vertexData, BufferUsageHint.StaticDraw);

        indexBuffer = GL.GenBuffer();
        GL.BindBuffer(BufferTarget.ElementArrayBuffer, indexBuffer);
        GL.BufferData(BufferTarget.ElementArrayBuffer, new IntPtr(indexData.Length * sizeof(uint)), indexData, BufferUsageHint.StaticDraw);

        // Unbind both targets (the book unbinds ElementArrayBuffer twice and leaves the vertex buffer
        // bound, which would turn every later client-array pointer into an offset).
        GL.BindBuffer(BufferTarget.ArrayBuffer, 0);
        GL.BindBuffer(BufferTarget.ElementArrayBuffer, 0);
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

    public override void Render()
    {
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(-7.0f, 5.0f, -7.0f), new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        GL.Disable(EnableCap.DepthTest);
        grid.Render();
        GL.Enable(EnableCap.DepthTest);

        GL.EnableClientState(ArrayCap.VertexArray);
        GL.EnableClientState(ArrayCap.ColorArray);

        GL.BindBuffer(BufferTarget.ArrayBuffer, vertexBuffer);
        GL.BindBuffer(BufferTarget.ElementArrayBuffer, indexBuffer);
        // With buffers bound, the last argument is a byte offset: the colours start after 8 * 3 floats.
        GL.VertexPointer(3, VertexPointerType.Float, 0, new IntPtr(0));
        GL.ColorPointer(3, ColorPointerType.Float, 0, new IntPtr(sizeof(float) * 8 * 3));
        GL.DrawElements(PrimitiveType.Triangles, numIndices, DrawElementsType.UnsignedInt, IntPtr.Zero);
        GL.BindBuffer(BufferTarget.ArrayBuffer, 0);
        GL.BindBuffer(BufferTarget.ElementArrayBuffer, 0);

        GL.DisableClientState(ArrayCap.ColorArray);
        GL.DisableClientState(ArrayCap.VertexArray);
    }

    public override void Shutdown()
    {
        GL.BindBuffer(BufferTarget.ArrayBuffer, 0);
        GL.BindBuffer(BufferTarget.ElementArrayBuffer, 0);
        GL.DeleteBuffer(vertexBuffer);
        GL.DeleteBuffer(indexBuffer);
        vertexBuffer = -1;
        indexBuffer = -1;
    }
}
