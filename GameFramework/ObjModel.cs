using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameFramework;

/// <summary>
/// Book section 1.10, "Loading Meshes": an OBJ mesh in one vertex buffer object, laid out
/// consecutively (all positions, then all normals, then all texture coordinates) and drawn with
/// <c>GL.DrawArrays</c>, because the flattened data needs no index buffer.
/// </summary>
public class OBJModel
{
    protected int vertexBuffer = -1;
    protected bool hasNormals = false;
    protected bool hasUvs = false;
    // Float counts, as in the book: numVerts is 3 per vertex, numUvs 2 per vertex.
    protected int numVerts = 0;
    protected int numNormals = 0;
    protected int numUvs = 0;

    /// <summary>Reads <paramref name="path"/> and uploads it; needs a current GL context.</summary>
    /// <exception cref="FileNotFoundException">The file is missing.</exception>
    /// <exception cref="InvalidDataException">The file is not valid OBJ.</exception>
    public OBJModel(string path) : this(ObjLoader.Load(path)) { }

    /// <summary>The largest vertex buffer made here: GL takes a 64-bit size, but the counts we draw with are <c>int</c>s.</summary>
    public const long MaxBufferBytes = int.MaxValue;

    /// <summary>Bytes of the one buffer that holds positions, normals and texture coordinates, counted in 64 bits.</summary>
    public static long VertexDataBytes(long positionFloats, long normalFloats, long uvFloats) =>
        (positionFloats + normalFloats + uvFloats) * sizeof(float);

    /// <exception cref="ArgumentException">The mesh needs a buffer larger than <see cref="MaxBufferBytes"/>; nothing is uploaded.</exception>
    public static void CheckSize(long positionFloats, long normalFloats, long uvFloats)
    {
        long bytes = VertexDataBytes(positionFloats, normalFloats, uvFloats);
        if (bytes > MaxBufferBytes)
            throw new ArgumentException($"a mesh of {positionFloats / 9} triangles needs {bytes} bytes of vertex data, more than the {MaxBufferBytes} one buffer takes here", nameof(positionFloats));
    }

    public OBJModel(ObjMesh mesh)
    {
        CheckSize(mesh.Positions.Length, mesh.Normals.Length, mesh.TexCoords.Length);
        hasNormals = mesh.HasNormals;
        hasUvs = mesh.HasTexCoords;
        numVerts = mesh.Positions.Length;
        numNormals = mesh.Normals.Length;
        numUvs = mesh.TexCoords.Length;

        if (numVerts > 0)
        {
            var min = new Vector3(float.MaxValue, float.MaxValue, float.MaxValue);
            var max = new Vector3(float.MinValue, float.MinValue, float.MinValue);
            for (int i = 0; i < numVerts; i += 3)
            {
                var p = new Vector3(mesh.Positions[i], mesh.Positions[i + 1], mesh.Positions[i + 2]);
                min = new Vector3(MathF.Min(min.X, p.X), MathF.Min(min.Y, p.Y), MathF.Min(min.Z, p.Z));
                max = new Vector3(MathF.Max(max.X, p.X), MathF.Max(max.Y, p.Y), MathF.Max(max.Z, p.Z));
            }
            (BoundsMin, BoundsMax) = (min, max);
        }

        var data = new float[numVerts + numNormals + numUvs];
        mesh.Positions.CopyTo(data, 0);
        mesh.Normals.CopyTo(data, numVerts);
        // OBJ's v runs up from the image's bottom edge; our textures have the image's top row at t = 0
        // (TexCoord2(0, 0) is the top-left, as in the book), so the picture needs t = 1 - v.
        for (int i = 0; i < numUvs; i += 2)
        {
            data[numVerts + numNormals + i] = mesh.TexCoords[i];
            data[numVerts + numNormals + i + 1] = 1.0f - mesh.TexCoords[i + 1];
        }

        vertexBuffer = GL.GenBuffer();
        GL.BindBuffer(BufferTarget.ArrayBuffer, vertexBuffer);
        GL.BufferData(BufferTarget.ArrayBuffer, new IntPtr(VertexDataBytes(numVerts, numNormals, numUvs)), data, BufferUsageHint.StaticDraw);
        GL.BindBuffer(BufferTarget.ArrayBuffer, 0);
    }

    /// <summary>Vertices drawn by <see cref="Render"/> (three per triangle).</summary>
    public int VertexCount => numVerts / 3;
    public bool HasNormals => hasNormals;
    public bool HasUvs => hasUvs;
    /// <summary>Corners of the axis-aligned box around the drawn vertices (zero for an empty mesh).</summary>
    public Vector3 BoundsMin { get; }
    public Vector3 BoundsMax { get; }
    /// <summary>The GL buffer name, or -1 once destroyed.</summary>
    public int VertexBuffer => vertexBuffer;

    public void Destroy()
    {
        if (vertexBuffer == -1) return;
        GL.BindBuffer(BufferTarget.ArrayBuffer, 0);
        GL.DeleteBuffer(vertexBuffer);
        vertexBuffer = -1;
    }

    public void Render(bool useNormals = true, bool useTextures = true)
    {
        if (vertexBuffer == -1) return;
        if (!hasNormals) useNormals = false;
        if (!hasUvs) useTextures = false;

        GL.EnableClientState(ArrayCap.VertexArray);
        if (useNormals) GL.EnableClientState(ArrayCap.NormalArray);
        if (useTextures) GL.EnableClientState(ArrayCap.TextureCoordArray);

        GL.BindBuffer(BufferTarget.ArrayBuffer, vertexBuffer);
        // With a buffer bound the last argument is a byte offset into it. The offsets always count
        // the normals, whether or not this call uses them.
        GL.VertexPointer(3, VertexPointerType.Float, 0, IntPtr.Zero);
        if (useNormals) GL.NormalPointer(NormalPointerType.Float, 0, new IntPtr(numVerts * sizeof(float)));
        if (useTextures) GL.TexCoordPointer(2, TexCoordPointerType.Float, 0, new IntPtr((numVerts + numNormals) * sizeof(float)));

        // The count is in vertices; numVerts counts floats.
        GL.DrawArrays(PrimitiveType.Triangles, 0, numVerts / 3);

        GL.BindBuffer(BufferTarget.ArrayBuffer, 0);
        if (useTextures) GL.DisableClientState(ArrayCap.TextureCoordArray);
        if (useNormals) GL.DisableClientState(ArrayCap.NormalArray);
        GL.DisableClientState(ArrayCap.VertexArray);
    }
}
