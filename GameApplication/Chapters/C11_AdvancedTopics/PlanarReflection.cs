using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.11 Reflections, the planar mirror as the book outlines it, on a square mirror slab floating in the sky:
/// <list type="number">
/// <item>the mirror's shape into the stencil buffer (1), with colour and depth writes off;</item>
/// <item>the scene mirrored by <c>GL.Scale(1, −1, 1)</c>, drawn only where the stencil is 1, so the upside-down
/// world shows only in the mirror. The scale turns every triangle's winding round, so the front face is
/// clockwise for this pass; the light is placed again under the mirrored matrix, so it is mirrored too; and a
/// clip plane (<c>GL.ClipPlane</c>, y ≥ 0 before mirroring) removes what is below the mirror — the yellow cube
/// hanging under the slab would otherwise be reflected up through it;</item>
/// <item>the mirror itself, a pale blue at 30 % over the reflection;</item>
/// <item>the scene normally.</item>
/// </list>
/// The head turns and a green ball circles it.
/// </summary>
public class PlanarReflection(bool useStencil = true, bool useClipPlane = true) : Game
{
    public const float MirrorHalfSize = 2.0f;
    public static readonly Vector3 Eye = new(0, 2.4f, 5.0f), Target = new(0, 0.3f, 0);
    public static readonly Vector3 Light = new(2.5f, 4.0f, 2.0f);
    public static readonly Vector3 HeadPosition = new(0, 1.2f, 0);
    public static readonly Vector3 RedCube = new(1.3f, 0.3f, -1.0f);
    public static readonly Vector3 UnderCube = new(-1.0f, -0.7f, 0.8f);
    public const float HeadTurnPerSecond = 40.0f;

    public bool UseStencil { get; private set; } = useStencil;
    public bool UseClipPlane { get; private set; } = useClipPlane;
    OBJModel head = null!;
    float time;

    public static Matrix4 View => Matrix4.LookAt(Eye, Target, Vector3.UnitY);
    public static Matrix4 HeadModel(float seconds) =>
        Matrix4.Translate(HeadPosition) * Matrix4.YRotation(-30.0f + HeadTurnPerSecond * seconds) * Matrix4.Scale(0.8f);
    public static Vector3 BallAt(float seconds)
    {
        float a = 90.0f * seconds * MathF.PI / 180.0f;
        return new Vector3(1.6f * MathF.Cos(a), 0.5f, 1.6f * MathF.Sin(a));
    }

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
        if (Input.KeyPressed(Key.S)) UseStencil = !UseStencil;
        if (Input.KeyPressed(Key.C)) UseClipPlane = !UseClipPlane;
    }

    public override void Render()
    {
        GL.LoadMatrix(View.OpenGL);

        // 1. The mirror's shape, into the stencil buffer only.
        GL.Clear(ClearBufferMask.StencilBufferBit);
        GL.Enable(EnableCap.StencilTest);
        GL.StencilFunc(StencilFunction.Always, 1, 0xFF);
        GL.StencilOp(StencilOp.Keep, StencilOp.Keep, StencilOp.Replace);
        GL.ColorMask(false, false, false, false);
        GL.DepthMask(false);
        DrawMirror();
        GL.ColorMask(true, true, true, true);
        GL.DepthMask(true);

        // 2. The mirrored world, inside the mirror only.
        GL.StencilFunc(StencilFunction.Equal, 1, 0xFF);
        GL.StencilOp(StencilOp.Keep, StencilOp.Keep, StencilOp.Keep);
        if (!UseStencil) GL.Disable(EnableCap.StencilTest);
        GL.PushMatrix();
        GL.Scale(1.0f, -1.0f, 1.0f);
        PlaceLight();                                             // the light, mirrored
        // Given under the mirrored matrix, the plane is in the unmirrored world: keep y ≥ 0, what is above the mirror.
        GL.ClipPlane(ClipPlaneName.ClipPlane0, new double[] { 0.0, 1.0, 0.0, 0.0 });
        if (UseClipPlane) GL.Enable(EnableCap.ClipPlane0);
        GL.FrontFace(FrontFaceDirection.Cw);                      // the mirror turned every winding round
        DrawObjects();
        GL.FrontFace(FrontFaceDirection.Ccw);
        GL.Disable(EnableCap.ClipPlane0);
        GL.PopMatrix();
        GL.Disable(EnableCap.StencilTest);

        // 3. The mirror's glass over its reflection.
        PlaceLight();
        GL.Disable(EnableCap.Lighting);
        GL.Enable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
        GL.Color4(0.75f, 0.85f, 1.0f, 0.3f);
        DrawMirror();
        GL.Disable(EnableCap.Blend);
        GL.Enable(EnableCap.Lighting);

        // 4. The world.
        DrawObjects();
    }

    void PlaceLight() =>
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { Light.X, Light.Y, Light.Z, 1.0f });

    static void DrawMirror()
    {
        GL.Begin(PrimitiveType.Quads);
        GL.Normal3(0.0f, 1.0f, 0.0f);
        GL.Vertex3(-MirrorHalfSize, 0.0f, MirrorHalfSize);
        GL.Vertex3(MirrorHalfSize, 0.0f, MirrorHalfSize);
        GL.Vertex3(MirrorHalfSize, 0.0f, -MirrorHalfSize);
        GL.Vertex3(-MirrorHalfSize, 0.0f, -MirrorHalfSize);
        GL.End();
    }

    void DrawObjects()
    {
        GL.PushMatrix();
        GL.MultMatrix(HeadModel(time).OpenGL);
        GL.Color3(0.95f, 0.6f, 0.3f);
        head.Render(true, false);
        GL.PopMatrix();

        Vector3 ball = BallAt(time);
        GL.PushMatrix();
        GL.Translate(ball.X, ball.Y, ball.Z);
        GL.Scale(0.35f, 0.35f, 0.35f);
        GL.Color3(0.2f, 0.85f, 0.3f);
        Primitives.DrawSphere(2);
        GL.PopMatrix();

        foreach (var (at, r, g, b) in new[] { (RedCube, 0.9f, 0.2f, 0.2f), (UnderCube, 0.95f, 0.9f, 0.2f) })
        {
            GL.PushMatrix();
            GL.Translate(at.X, at.Y, at.Z);
            GL.Scale(0.3f, 0.3f, 0.3f);
            GL.Color3(r, g, b);
            Primitives.Cube();
            GL.PopMatrix();
        }
    }

    public override void Shutdown() => head.Destroy();
}
