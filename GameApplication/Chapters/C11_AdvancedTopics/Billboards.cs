using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.3 Billboarding, built as the book describes: take the camera's forward vector (from the view matrix,
/// as frustum culling did) and invert it: that is the billboard's forward; keep the billboard's up; make its
/// right orthogonal with right = up × forward; put the three and the position in a model matrix.
/// <list type="bullet">
/// <item>left (x &lt; 0): trees as <b>cylindrical</b> billboards — up stays the world's Y, forward is the inverted
/// camera forward flattened onto the ground, so the trees turn to the camera and stay upright;</item>
/// <item>right (x &gt; 0): the same tree quads <b>fixed</b>, all facing +Z: seen from the side they go thin;</item>
/// <item>above: glowing sprites as <b>spherical</b> billboards — up is the camera's up, so they lie in the
/// screen's plane whatever the camera does (flashes, particles).</item>
/// </list>
/// The camera circles the field. <c>probe</c> draws one solid quad of each kind and nothing else, for the checks.
/// </summary>
public sealed class Billboards(bool probe = false) : Game
{
    int tree = -1, glow = -1;
    float seconds;

    public static Vector3 Eye(float seconds)
    {
        float a = (90f + 20f * seconds) * MathF.PI / 180f;
        return new Vector3(13f * MathF.Cos(a), 7f, 13f * MathF.Sin(a));
    }

    public static Matrix4 View(float seconds) => Matrix4.LookAt(Eye(seconds), new Vector3(0f, 1.5f, 0f), new Vector3(0f, 1f, 0f));

    public static Matrix4 Projection(int width, int height) => Matrix4.Perspective(60f, width / (float)height, 0.5f, 100f);

    /// <summary>The model matrix of a billboard at <paramref name="position"/>: columns right, up, forward, position.</summary>
    /// <param name="view">The camera's view matrix: its rows are the camera's right, up and −forward.</param>
    /// <param name="spherical">Up = the camera's up (faces the screen); otherwise up = world Y (stays upright).</param>
    public static Matrix4 BillboardMatrix(Matrix4 view, Vector3 position, bool spherical)
    {
        var m = view.Matrix;
        var cameraForward = new Vector3(-m[8], -m[9], -m[10]);
        var cameraUp = new Vector3(m[4], m[5], m[6]);
        Vector3 forward = -cameraForward, up;
        if (spherical)
        {
            up = cameraUp;
        }
        else
        {
            up = new Vector3(0f, 1f, 0f);
            forward = Vector3.Normalize(new Vector3(forward.X, 0f, forward.Z)); // keep the billboard upright
        }
        Vector3 right = Vector3.Normalize(Vector3.Cross(up, forward));
        return new Matrix4(
            right.X, up.X, forward.X, position.X,
            right.Y, up.Y, forward.Y, position.Y,
            right.Z, up.Z, forward.Z, position.Z,
            0f, 0f, 0f, 1f);
    }

    /// <summary>Where the trees stand: a 4x5 grid on each side of x = 0 (left billboarded, right fixed).</summary>
    public static IEnumerable<Vector3> TreePositions(bool left)
    {
        for (int row = 0; row < 5; row++)
            for (int col = 0; col < 4; col++)
                yield return new Vector3((left ? -1 : 1) * (1.8f + 1.6f * col + 0.4f * (row % 2)), 0f, -4f + 2f * row);
    }

    public static readonly Vector3 ProbeCylindrical = new(-3f, 0f, 0f), ProbeFixed = new(3f, 0f, 0f), ProbeSpherical = new(0f, 0.75f, 0f);

    public override void Initialize()
    {
        TextureManager.Instance.Initialize();
        tree = TextureManager.Instance.LoadTexture("Assets/tree.png", generateMipmaps: true);
        glow = TextureManager.Instance.LoadTexture("Assets/fire.png");
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Projection(width, height).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime) => seconds += dTime;

    /// <summary>A quad in the model's XY plane facing +Z: <paramref name="width"/> wide, from y = 0 up (a tree) or centred (a sprite).</summary>
    static void Quad(float width, float height, bool centred)
    {
        float bottom = centred ? -height / 2 : 0f;
        GL.Begin(PrimitiveType.Quads);
        GL.TexCoord2(0f, 1f); GL.Vertex3(-width / 2, bottom, 0f);
        GL.TexCoord2(1f, 1f); GL.Vertex3(width / 2, bottom, 0f);
        GL.TexCoord2(1f, 0f); GL.Vertex3(width / 2, bottom + height, 0f);
        GL.TexCoord2(0f, 0f); GL.Vertex3(-width / 2, bottom + height, 0f);
        GL.End();
    }

    public override void Render()
    {
        var view = View(seconds);
        GL.LoadMatrix(view.OpenGL);

        if (probe)
        {
            foreach (var (position, kind, r, g, b) in new[] { (ProbeCylindrical, 0, 1f, 0f, 0f), (ProbeFixed, 1, 0f, 0f, 1f), (ProbeSpherical, 2, 1f, 1f, 0f) })
            {
                GL.PushMatrix();
                if (kind == 1) GL.Translate(position.X, position.Y, position.Z);
                else GL.MultMatrix(BillboardMatrix(view, position, spherical: kind == 2).OpenGL);
                GL.Color3(r, g, b);
                Quad(kind == 2 ? 1.5f : 2f, kind == 2 ? 1.5f : 3f, centred: kind == 2);
                GL.PopMatrix();
            }
            GL.Color3(1f, 1f, 1f);
            return;
        }

        // The ground.
        GL.Color3(0.35f, 0.55f, 0.3f);
        GL.Begin(PrimitiveType.Quads);
        GL.Vertex3(-12f, 0f, -12f); GL.Vertex3(-12f, 0f, 12f); GL.Vertex3(12f, 0f, 12f); GL.Vertex3(12f, 0f, -12f);
        GL.End();
        GL.Color3(0.9f, 0.9f, 0.9f); // a white line between the two halves
        GL.Begin(PrimitiveType.Quads);
        GL.Vertex3(-0.05f, 0.01f, -12f); GL.Vertex3(-0.05f, 0.01f, 12f); GL.Vertex3(0.05f, 0.01f, 12f); GL.Vertex3(0.05f, 0.01f, -12f);
        GL.End();

        // Trees: alpha test keeps their transparent surroundings out of the depth buffer, so order does not matter.
        GL.Color3(1f, 1f, 1f);
        GL.Enable(EnableCap.Texture2D);
        GL.Enable(EnableCap.AlphaTest);
        GL.AlphaFunc(AlphaFunction.Greater, 0.5f);
        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(tree));
        foreach (var position in TreePositions(left: true))
        {
            GL.PushMatrix();
            GL.MultMatrix(BillboardMatrix(view, position, spherical: false).OpenGL);
            Quad(1.6f, 2.4f, centred: false);
            GL.PopMatrix();
        }
        foreach (var position in TreePositions(left: false))
        {
            GL.PushMatrix();
            GL.Translate(position.X, position.Y, position.Z); // no rotation: always facing +Z
            Quad(1.6f, 2.4f, centred: false);
            GL.PopMatrix();
        }
        GL.Disable(EnableCap.AlphaTest);

        // Glows above the field: spherical billboards, added to what is behind them and writing no depth.
        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(glow));
        GL.Enable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.One, BlendingFactorDest.One);
        GL.DepthMask(false);
        for (int i = 0; i < 5; i++)
        {
            GL.PushMatrix();
            GL.MultMatrix(BillboardMatrix(view, new Vector3(-6f + 3f * i, 4.5f, -2f), spherical: true).OpenGL);
            Quad(1.4f, 1.4f, centred: true);
            GL.PopMatrix();
        }
        GL.DepthMask(true);
        GL.Disable(EnableCap.Blend);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.Disable(EnableCap.Texture2D);
    }

    public override void Shutdown()
    {
        TextureManager.Instance.UnloadTexture(tree);
        TextureManager.Instance.UnloadTexture(glow);
        TextureManager.Instance.Shutdown();
        GL.Disable(EnableCap.DepthTest);
    }
}
