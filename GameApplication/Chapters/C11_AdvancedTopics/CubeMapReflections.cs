using GameFramework;
using GameFramework.Imaging;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.12 Cube Mapped Reflections (GL 1.3 cube maps). A mirror ball at the origin and coloured cubes
/// around it: red and green on the sides, yellow above, magenta below, and a ring of four (orange, blue,
/// white, purple) turning round it at 20° a second.
/// <para>Dynamic: every frame the scene without the ball is rendered six times from the ball's centre, 90° wide
/// and square, looking along +X, −X, +Y, −Y, +Z, −Z with the up vectors the cube-map faces are laid out with
/// (−Y for the four sides, +Z and −Z for top and bottom), each copied from the back buffer into its face with
/// <c>CopyTexSubImage2D</c>. Then the ball is drawn with <c>TexGen</c> <c>ReflectionMap</c> on s, t and r: GL
/// reflects the view direction about each vertex normal, in eye space; the texture matrix turns that back into
/// world directions (the inverse of the view's rotation), and the cube map returns what lies that way.</para>
/// <para>Static (<c>cube-map-sky</c>): the simpler case, six pictures loaded once (<c>Assets/sky_*.png</c>,
/// drawn by <c>Tools/AssetGen</c> from each texel's direction so the faces join without seams: clouds and a sun
/// above the horizon, a checked ground below it, and each face's name in big letters) — drawn as a sky box and
/// reflected in the ball: the ball shows the sky behind the camera, "+Z" reversed as in any mirror. The dynamic scene draws the same sky box behind its cubes, in every one
/// of the six views too.</para>
/// </summary>
public class CubeMapReflections(bool dynamic = true) : Game
{
    public const int FaceSize = 128;
    public const float FieldOfView = 40.0f;
    public static readonly Vector3 Eye = new(0, 1.5f, 7.5f), Target = new(0, 0, 0);
    public const float BallRadius = 1.3f, CubeHalfSize = 0.45f, RingRadius = 3.2f, RingTurnPerSecond = 20.0f;

    public bool Dynamic { get; } = dynamic;
    int skyMap;  // the six sky images, made once
    int cubeMap; // what the ball reflects: the sky map itself, or (dynamic) the six views rendered each frame
    float time;

    public static Matrix4 View => Matrix4.LookAt(Eye, Target, Vector3.UnitY);

    /// <summary>The surrounding cubes at a time: centre and colour.</summary>
    public static (Vector3 Centre, (float R, float G, float B) Colour)[] Cubes(float seconds)
    {
        var cubes = new List<(Vector3, (float, float, float))>
        {
            (new Vector3(3.2f, 0, 0), (0.9f, 0.1f, 0.1f)),     // +X red
            (new Vector3(-3.2f, 0, 0), (0.1f, 0.8f, 0.1f)),    // −X green
            (new Vector3(0, 3.2f, 0), (0.95f, 0.9f, 0.1f)),    // +Y yellow
            (new Vector3(0, -3.2f, 0), (0.9f, 0.1f, 0.9f)),    // −Y magenta
        };
        (float, float, float)[] ring = [(1.0f, 0.5f, 0.0f), (0.1f, 0.2f, 0.95f), (1.0f, 1.0f, 1.0f), (0.5f, 0.1f, 0.7f)];
        for (int i = 0; i < ring.Length; i++)
        {
            float a = (45.0f + 90.0f * i + RingTurnPerSecond * seconds) * MathF.PI / 180.0f;
            cubes.Add((new Vector3(RingRadius * MathF.Sin(a), 0, RingRadius * MathF.Cos(a)), ring[i]));
        }
        return cubes.ToArray();
    }

    /// <summary>The face targets in GL's order, with the direction each looks along, its up vector, and the sky's
    /// picture for it (<c>Tools/AssetGen</c> draws them in this layout).</summary>
    static readonly (TextureTarget Face, Vector3 Forward, Vector3 Up, string Sky)[] Faces =
    [
        (TextureTarget.TextureCubeMapPositiveX, new Vector3(1, 0, 0), new Vector3(0, -1, 0), "Assets/sky_posx.png"),
        (TextureTarget.TextureCubeMapNegativeX, new Vector3(-1, 0, 0), new Vector3(0, -1, 0), "Assets/sky_negx.png"),
        (TextureTarget.TextureCubeMapPositiveY, new Vector3(0, 1, 0), new Vector3(0, 0, 1), "Assets/sky_posy.png"),
        (TextureTarget.TextureCubeMapNegativeY, new Vector3(0, -1, 0), new Vector3(0, 0, -1), "Assets/sky_negy.png"),
        (TextureTarget.TextureCubeMapPositiveZ, new Vector3(0, 0, 1), new Vector3(0, -1, 0), "Assets/sky_posz.png"),
        (TextureTarget.TextureCubeMapNegativeZ, new Vector3(0, 0, -1), new Vector3(0, -1, 0), "Assets/sky_negz.png"),
    ];

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        skyMap = NewCubeMap(sky: true);
        cubeMap = Dynamic ? NewCubeMap(sky: false) : skyMap;
    }

    /// <summary>A cube map of six FaceSize² faces: the sky images, or empty ones for rendering into.</summary>
    static int NewCubeMap(bool sky)
    {
        int texture = GL.GenTexture();
        GL.BindTexture(TextureTarget.TextureCubeMap, texture);
        GL.TexParameter(TextureTarget.TextureCubeMap, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.Linear);
        GL.TexParameter(TextureTarget.TextureCubeMap, TextureParameterName.TextureMagFilter, (int)TextureMagFilter.Linear);
        GL.TexParameter(TextureTarget.TextureCubeMap, TextureParameterName.TextureWrapS, (int)TextureWrapMode.ClampToEdge);
        GL.TexParameter(TextureTarget.TextureCubeMap, TextureParameterName.TextureWrapT, (int)TextureWrapMode.ClampToEdge);
        GL.TexParameter(TextureTarget.TextureCubeMap, TextureParameterName.TextureWrapR, (int)TextureWrapMode.ClampToEdge);
        foreach (var (face, _, _, picture) in Faces)
        {
            // The picture's top row is the face's first row (t = −1), as GL lays cube-map faces out.
            if (sky) GL.TexImage2D(face, 0, PixelInternalFormat.Rgb8, FaceSize, FaceSize, 0, PixelFormat.Rgba, PixelType.UnsignedByte, Png.Read(AssetPaths.Full(picture)).Pixels);
            else GL.TexImage2D(face, 0, PixelInternalFormat.Rgb8, FaceSize, FaceSize, 0, PixelFormat.Rgb, PixelType.UnsignedByte, IntPtr.Zero);
        }
        GL.BindTexture(TextureTarget.TextureCubeMap, 0);
        return texture;
    }

    public override void Update(float dTime) => time += dTime;

    public override void Render()
    {
        if (Dynamic) RenderCubeMap();

        GL.Viewport(0, 0, Width, Height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Matrix4.Perspective(FieldOfView, (float)Width / Height, 0.1f, 100.0f).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadMatrix(View.OpenGL);
        DrawSkyBox(Eye);
        if (Dynamic) DrawSurroundings();
        DrawMirrorBall();
    }

    /// <summary>Six 90° views from the ball's centre, each copied into its face of the cube map.</summary>
    void RenderCubeMap()
    {
        GL.Viewport(0, 0, FaceSize, FaceSize);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Matrix4.Perspective(90.0f, 1.0f, 0.1f, 100.0f).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.BindTexture(TextureTarget.TextureCubeMap, cubeMap);
        foreach (var (face, forward, up, _) in Faces)
        {
            GL.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
            GL.LoadMatrix(Matrix4.LookAt(Vector3.Zero, forward, up).OpenGL);
            DrawSkyBox(Vector3.Zero);
            GL.BindTexture(TextureTarget.TextureCubeMap, cubeMap);
            DrawSurroundings();
            GL.CopyTexSubImage2D(face, 0, 0, 0, 0, 0, FaceSize, FaceSize);
        }
        GL.BindTexture(TextureTarget.TextureCubeMap, 0);
        GL.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
    }

    void DrawSurroundings()
    {
        foreach (var (centre, (r, g, b)) in Cubes(time))
        {
            GL.PushMatrix();
            GL.Translate(centre.X, centre.Y, centre.Z);
            GL.Scale(CubeHalfSize, CubeHalfSize, CubeHalfSize);
            GL.Color3(r, g, b);
            Primitives.Cube();
            GL.PopMatrix();
        }
    }

    /// <summary>The ball, its colour taken from the cube map in the direction of the reflected view ray.</summary>
    void DrawMirrorBall()
    {
        foreach (var (coord, cap) in new[] { (TextureCoordName.S, EnableCap.TextureGenS), (TextureCoordName.T, EnableCap.TextureGenT), (TextureCoordName.R, EnableCap.TextureGenR) })
        {
            GL.TexGen(coord, TextureGenParameter.TextureGenMode, (int)TextureGenMode.ReflectionMap);
            GL.Enable(cap);
        }
        // ReflectionMap gives eye-space directions; the view's inverse rotation turns them into world ones.
        Matrix4 toWorld = Matrix4.Inverse(View);
        toWorld[0, 3] = toWorld[1, 3] = toWorld[2, 3] = 0.0f;
        GL.MatrixMode(MatrixMode.Texture);
        GL.LoadMatrix(toWorld.OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.BindTexture(TextureTarget.TextureCubeMap, cubeMap);
        GL.Enable(EnableCap.TextureCubeMap);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Replace);
        // The scale would lengthen the normals too, and the reflection formula needs unit ones.
        GL.Enable(EnableCap.Normalize);
        GL.PushMatrix();
        GL.Scale(BallRadius, BallRadius, BallRadius);
        Primitives.DrawSphere(3);
        GL.PopMatrix();
        GL.Disable(EnableCap.Normalize);
        GL.Disable(EnableCap.TextureCubeMap);
        GL.BindTexture(TextureTarget.TextureCubeMap, 0);
        GL.MatrixMode(MatrixMode.Texture);
        GL.LoadIdentity();
        GL.MatrixMode(MatrixMode.Modelview);
        GL.Disable(EnableCap.TextureGenS);
        GL.Disable(EnableCap.TextureGenT);
        GL.Disable(EnableCap.TextureGenR);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Modulate);
    }

    /// <summary>A big cube round <paramref name="centre"/> (the eye) whose texture coordinates are its own
    /// corner directions, so it shows the sky map as if infinitely far; it writes no depth.</summary>
    void DrawSkyBox(Vector3 centre)
    {
        GL.DepthMask(false);
        GL.Disable(EnableCap.CullFace);
        GL.BindTexture(TextureTarget.TextureCubeMap, skyMap);
        GL.Enable(EnableCap.TextureCubeMap);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Replace);
        GL.PushMatrix();
        GL.Translate(centre.X, centre.Y, centre.Z);
        GL.Begin(PrimitiveType.Triangles);
        foreach (var v in Primitives.CubeTriangles())
        {
            GL.TexCoord3(v.X, v.Y, v.Z);
            GL.Vertex3(v.X * 50.0f, v.Y * 50.0f, v.Z * 50.0f);
        }
        GL.End();
        GL.PopMatrix();
        GL.Disable(EnableCap.TextureCubeMap);
        GL.BindTexture(TextureTarget.TextureCubeMap, 0);
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Modulate);
        GL.Enable(EnableCap.CullFace);
        GL.DepthMask(true);
    }

    public override void Shutdown()
    {
        if (cubeMap != skyMap) GL.DeleteTexture(cubeMap);
        GL.DeleteTexture(skyMap);
    }
}
