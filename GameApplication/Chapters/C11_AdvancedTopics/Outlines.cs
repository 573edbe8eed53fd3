using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>How <see cref="Outlines"/> draws the outline.</summary>
public enum OutlineMethod
{
    /// <summary>No outline (the picture the tests hold the outlines against).</summary>
    None,
    /// <summary>The book's Borderlands hack: a black copy scaled to 1.1 behind the model.</summary>
    ScaledHack,
    /// <summary>The back faces as thick black lines, culling the front faces.</summary>
    BackFaceLines,
}

/// <summary>
/// 1.11.7 Outlines on the project's head, turning. The book's hack: depth writes off, the model scaled to 1.1,
/// lighting and textures off, drawn black; then everything restored and the model drawn normally at 1.0. It
/// is fast but it scales about the model's origin, not about each part: the ears, away from the centre, move
/// out by a tenth of their distance, so their outline is thick on the outside and missing where they meet the
/// head, and concave places (between ear and head) get none. With depth writes off the black copy is also
/// painted over by anything drawn later.
/// <para>The version that works on any shape draws the model normally, then only its back faces
/// (<c>CullFace(Front)</c>) as 8-pixel black lines with the depth test at <c>Lequal</c>: every back face lies
/// behind the front ones except along the silhouette, where its thick edges stick out by the same width all
/// round, ears and snout included (H switches).</para>
/// </summary>
public class Outlines(OutlineMethod method) : Game
{
    public static readonly Vector3 Eye = new(0, 0.8f, 5.0f), Target = new(0, 0, 0);
    public const float TurnPerSecond = 30.0f, StartTurn = -40.0f;
    public OutlineMethod Method { get; private set; } = method;
    OBJModel head = null!;
    float time;

    public static Matrix4 View => Matrix4.LookAt(Eye, Target, Vector3.UnitY);
    public static Matrix4 Model(float seconds) => Matrix4.YRotation(StartTurn + TurnPerSecond * seconds);

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        // Lighting, as the shadow scenes light their stage: colour material, a dim global ambient and a white
        // diffuse light 0 (placed in Render, after the view).
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Enable(EnableCap.ColorMaterial);
        GL.ColorMaterial(MaterialFace.Front, ColorMaterialParameter.AmbientAndDiffuse);
        GL.LightModel(LightModelParameter.LightModelAmbient, new float[] { 0.3f, 0.3f, 0.3f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { 0.0f, 0.0f, 0.0f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new float[] { 0.8f, 0.8f, 0.8f, 1.0f });
        head = new OBJModel(Path.Combine(AppContext.BaseDirectory, AssetPaths.TestObject));
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Matrix4.Perspective(60.0f, (float)width / height, 0.1f, 100.0f).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime)
    {
        time += dTime;
        if (Input.KeyPressed(Key.H))
            Method = Method == OutlineMethod.ScaledHack ? OutlineMethod.BackFaceLines : OutlineMethod.ScaledHack;
    }

    public override void Render()
    {
        GL.LoadMatrix(View.OpenGL);
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 2.0f, 3.0f, 5.0f, 1.0f });
        GL.MultMatrix(Model(time).OpenGL);

        if (Method == OutlineMethod.ScaledHack)
        {
            // The book's hack: a bigger black model that the real one is then drawn over.
            GL.DepthMask(false);
            GL.Disable(EnableCap.Lighting);
            GL.Disable(EnableCap.Texture2D);
            GL.PushMatrix();
            GL.Scale(1.1f, 1.1f, 1.1f);
            GL.Color3(0.0f, 0.0f, 0.0f);
            head.Render(false, false);
            GL.PopMatrix();
            GL.Enable(EnableCap.Lighting);
            GL.DepthMask(true);
        }

        GL.Color3(0.95f, 0.6f, 0.3f);
        head.Render(true, false);

        if (Method == OutlineMethod.BackFaceLines)
        {
            // The back faces' edges, thick and black; only those along the silhouette pass the depth test.
            GL.Disable(EnableCap.Lighting);
            GL.CullFace(CullFaceMode.Front);
            GL.PolygonMode(MaterialFace.Back, PolygonMode.Line);
            GL.LineWidth(8.0f);
            GL.DepthFunc(DepthFunction.Lequal);
            GL.Color3(0.0f, 0.0f, 0.0f);
            head.Render(false, false);
            GL.DepthFunc(DepthFunction.Less);
            GL.LineWidth(1.0f);
            GL.PolygonMode(MaterialFace.Back, PolygonMode.Fill);
            GL.CullFace(CullFaceMode.Back);
            GL.Enable(EnableCap.Lighting);
        }
    }

    public override void Shutdown() => head.Destroy();
}
