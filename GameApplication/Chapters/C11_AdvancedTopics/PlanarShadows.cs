using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.8 Planar Shadows. The matrix the book does not give flattens the casters onto the floor along the
/// light's rays: M = (P·L)·I − L ⊗ P for the floor plane P and the light L (<see cref="ShadowMatrix"/>).
/// Drawn black at 50 % over the floor, it is the shadow; then the casters are drawn normally.
/// <para>Two things go wrong without the stencil buffer: where flattened triangles overlap (the ears over
/// the head) the shadow is blended twice and gets darker, and the flattened model does not stop at the
/// floor's edge. So the floor first writes 1 into the stencil buffer; the shadow is drawn only where the
/// stencil is 1 and increments it, so every pixel is darkened once and only on the floor.</para>
/// <para>The artefacts the book names stay: nothing shadows itself, and the pillar gets no shadow — the
/// shadow is a picture on the floor's plane. The light circles the scene (45° a second).</para>
/// </summary>
public class PlanarShadows(bool useStencil = true) : Game
{
    readonly ShadowStage stage = new();
    public bool UseStencil { get; private set; } = useStencil;
    float time;

    /// <summary>The light at a time: 3.2 units out, 3.4 up (low enough to stay in the camera's view all round),
    /// going round.</summary>
    public static Vector3 LightAt(float seconds)
    {
        float a = (30.0f + 45.0f * seconds) * MathF.PI / 180.0f;
        return new Vector3(3.2f * MathF.Sin(a), 3.4f, 3.2f * MathF.Cos(a));
    }

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        ShadowStage.SetUpLighting();
        stage.Initialize();
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Matrix4.Perspective(ShadowStage.FieldOfView, (float)width / height, ShadowStage.Near, ShadowStage.Far).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime)
    {
        time += dTime;
        if (Input.KeyPressed(Key.S)) UseStencil = !UseStencil;
    }

    public override void Render()
    {
        Vector3 light = LightAt(time);
        GL.LoadMatrix(ShadowStage.HighView.OpenGL);
        ShadowStage.PlaceLight(light);

        // 1. The floor, marking its pixels with 1 in the stencil buffer.
        GL.Clear(ClearBufferMask.StencilBufferBit);
        GL.Enable(EnableCap.StencilTest);
        GL.StencilFunc(StencilFunction.Always, 1, 0xFF);
        GL.StencilOp(StencilOp.Keep, StencilOp.Keep, StencilOp.Replace);
        stage.DrawFloor();

        // 2. The shadow: the casters flattened by the shadow matrix, black at 50 %. It lies in the floor's
        // plane, so the depth test is off (it would fight the floor); the casters drawn next cover it.
        if (UseStencil)
        {
            GL.StencilFunc(StencilFunction.Equal, 1, 0xFF);                 // only on the floor
            GL.StencilOp(StencilOp.Keep, StencilOp.Keep, StencilOp.Incr);   // and once: the pixel becomes 2
        }
        else GL.Disable(EnableCap.StencilTest);
        GL.Disable(EnableCap.Lighting);
        GL.Disable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
        GL.Color4(0.0f, 0.0f, 0.0f, 0.5f);
        GL.PushMatrix();
        GL.MultMatrix(ShadowMatrix.Project(ShadowStage.FloorPlane, new Vector4(light, 1.0f)).OpenGL);
        stage.DrawCasters(ownColours: false);
        GL.PopMatrix();

        GL.Disable(EnableCap.Blend);
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Lighting);
        GL.Disable(EnableCap.StencilTest);
        GL.StencilFunc(StencilFunction.Always, 0, 0xFF);
        GL.StencilOp(StencilOp.Keep, StencilOp.Keep, StencilOp.Keep);

        // 3. The casters themselves, lit.
        stage.DrawCasters();
        ShadowStage.DrawLightMarker(light);
    }

    public override void Shutdown() => stage.Shutdown();
}
