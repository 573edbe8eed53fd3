using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.13 Sorting Objects: the book's scene-graph sketch at work. A taxi-textured cube (opaque) stands behind
/// a file of four transparent hut planes, one behind the other (z = 1.5, 0.5, -0.5, -1.5, each a little further
/// right), added to the tree front to back, the order you would write them; the camera swings from the left
/// (-55°) to the right (+55°) over four seconds. The scene renders the opaque pass, then collects the
/// transparent renderers and (when <paramref name="sorted"/>) bubble-sorts them far to near. Unsorted, the
/// nearer huts are drawn first: their transparent texels write depth and cut the huts behind them away.
/// </summary>
public sealed class SortingObjects(bool sorted) : Game
{
    public const float SwingSeconds = 4f;
    readonly Scene scene = new("Sorting") { SortTransparent = sorted };
    int taxi = -1, houses = -1;
    float time;

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        TextureManager.Instance.Initialize();
        taxi = TextureManager.Instance.LoadTexture("Assets/crazy_taxi.png");
        houses = TextureManager.Instance.LoadTexture("Assets/houses.png");
        scene.View = ViewAt(0f);

        var cube = scene.Root.AddChild(new GameObject("Taxi cube") { LocalTransform = Matrix4.Translate(0f, 1f, -3f) });
        cube.AddComponent(new MeshRenderer(Primitives.CubeTriangles().Select(v =>
            (new Vector3(v.X, v.Y, v.Z), (Vector3?)new Vector3(v.NX, v.NY, v.NZ), (Vector2?)new Vector2(v.U, v.V))),
            TextureManager.Instance.GetGLHandle(taxi)));

        // A parent holds the file of huts, so each hut's world transform is row * hut.
        var row = scene.Root.AddChild(new GameObject("Huts") { LocalTransform = Matrix4.Translate(0f, 1.5f, 0f) });
        for (int i = 0; i < HutCount; i++)
        {
            bool brown = i % 2 == 0;
            var hut = row.AddChild(new GameObject($"Hut {i}")
            {
                LocalTransform = Matrix4.Translate(HutPosition(i) - new Vector3(0f, 1.5f, 0f)) * Matrix4.Scale(3f * (brown ? 0.57f : 0.53f), 3f, 1f),
            });
            hut.AddComponent(new MeshRenderer(HutQuad(brown ? (0, 0, 186, 326) : (332, 0, 180, 336)),
                TextureManager.Instance.GetGLHandle(houses), usingAlpha: true));
        }
    }

    public const int HutCount = 4;

    /// <summary>The centre of hut <paramref name="i"/> in world space: the nearest (z = 1.5) first, as the tree holds them.</summary>
    public static Vector3 HutPosition(int i) => new(-0.6f + 0.4f * i, 1.5f, 1.5f - 1.0f * i);

    /// <summary>A unit square in the local XY plane facing +Z, UV'd to an atlas rectangle of houses.png.</summary>
    static IEnumerable<(Vector3, Vector3?, Vector2?)> HutQuad((int X, int Y, int W, int H) r)
    {
        float uL = r.X / 512f, uR = (r.X + r.W) / 512f, vT = r.Y / 512f, vB = (r.Y + r.H) / 512f;
        var normal = (Vector3?)new Vector3(0, 0, 1);
        (Vector3, Vector3?, Vector2?) V(float x, float y, float u, float v) => (new Vector3(x, y, 0), normal, new Vector2(u, v));
        return [V(0.5f, 0.5f, uR, vT), V(-0.5f, 0.5f, uL, vT), V(-0.5f, -0.5f, uL, vB),
                V(0.5f, 0.5f, uR, vT), V(-0.5f, -0.5f, uL, vB), V(0.5f, -0.5f, uR, vB)];
    }

    /// <summary>The camera at time <paramref name="seconds"/>: on a circle of radius 5.5 around the origin, from -55° to +55°.</summary>
    public static Vector3 CameraAt(float seconds)
    {
        float t = Math.Clamp(seconds / SwingSeconds, 0f, 1f);
        float angle = (-55f + 110f * t) * MathF.PI / 180f;
        return new Vector3(5.5f * MathF.Sin(angle), 2.2f, 5.5f * MathF.Cos(angle));
    }

    public static Matrix4 ViewAt(float seconds) => Matrix4.LookAt(CameraAt(seconds), new Vector3(0f, 1.2f, -0.5f), new Vector3(0f, 1f, 0f));

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        float aspect = (float)width / (float)height;
        Matrix4 perspective = Matrix4.Perspective(60.0f, aspect, 0.01f, 1000.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime)
    {
        time += dTime;
        scene.View = ViewAt(time);
        scene.Update(dTime);
    }

    public override void Render()
    {
        GL.LoadMatrix(Matrix4.Transpose(scene.View).Matrix);
        GL.Disable(EnableCap.DepthTest);
        new Grid(true).Render();
        GL.Enable(EnableCap.DepthTest);
        GL.Color3(1f, 1f, 1f);
        scene.Render();
    }

    public override void Shutdown()
    {
        TextureManager.Instance.UnloadTexture(taxi);
        TextureManager.Instance.UnloadTexture(houses);
        TextureManager.Instance.Shutdown();
    }
}
