using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.9 Stencil ("Stencyl") Shadows, the DOOM 3 shadow volumes. For each caster the silhouette as seen from
/// the light (<see cref="EdgeMesh.Silhouette"/>: edges between a lit and an unlit triangle) is extruded away
/// from the light to infinity (w = 0 vertices), closed by the lit triangles in front and the unlit ones
/// pushed to infinity behind. The volume is never seen; it only counts in the stencil buffer:
/// <list type="number">
/// <item>the scene with ambient light only, filling the depth buffer;</item>
/// <item>the volumes with colour and depth writes off, z-fail ("Carmack's reverse"): back faces add 1 and
/// front faces subtract 1 where they are <b>behind</b> the visible surface, wrapping
/// (<c>GL_EXT_stencil_wrap</c>'s IncrWrap/DecrWrap) so the order of the faces does not matter;</item>
/// <item>the scene again with the light on, only where the count is 0: the pixels outside every volume.</item>
/// </list>
/// Counting behind the surface instead of in front of it (z-pass) breaks when the near plane cuts a volume —
/// when the camera stands in a shadow, as it does from frame 240 (Z switches to z-pass to see it fail). The
/// back cap at infinity needs a projection without a far plane (<see cref="InfinitePerspective"/>). The head
/// shadows itself, the floor and the pillar.
/// </summary>
public class ShadowVolumes(bool zFail = true) : Game
{
    readonly ShadowStage stage = new();
    (EdgeMesh Mesh, Matrix4 Model)[] casters = [];
    public bool ZFail { get; private set; } = zFail;
    float time;

    /// <summary>gluPerspective with the far plane taken to infinity: row 2 is the limit of (n+f)/(n−f),
    /// 2fn/(n−f) as f → ∞, less a hair so points at infinity (w = 0) land just inside depth 1 and are not clipped.</summary>
    public static Matrix4 InfinitePerspective(float fov, float aspect, float near)
    {
        float f = 1.0f / MathF.Tan(fov * MathF.PI / 360.0f);
        const float epsilon = 1e-6f;
        return new Matrix4(
            f / aspect, 0, 0, 0,
            0, f, 0, 0,
            0, 0, epsilon - 1.0f, (epsilon - 2.0f) * near,
            0, 0, -1, 0);
    }

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        ShadowStage.SetUpLighting();
        stage.Initialize();
        casters = stage.CasterEdges();
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(InfinitePerspective(ShadowStage.FieldOfView, (float)width / height, ShadowStage.Near).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime)
    {
        time += dTime;
        if (Input.KeyPressed(Key.Z)) ZFail = !ZFail;
    }

    public override void Render()
    {
        Vector3 light = ShadowStage.FixedLight;
        var (eye, target) = ShadowStage.CameraAt(time);
        GL.LoadMatrix(ShadowStage.View(eye, target).OpenGL);
        ShadowStage.PlaceLight(light);

        // 1. Ambient only: the colour of the shadows, and the depth of every visible surface.
        GL.Disable(EnableCap.Light0);
        stage.DrawFloor();
        stage.DrawCasters();

        // 2. Count the volumes in the stencil buffer, drawing nothing.
        GL.Clear(ClearBufferMask.StencilBufferBit);
        GL.ColorMask(false, false, false, false);
        GL.DepthMask(false);
        GL.Enable(EnableCap.StencilTest);
        GL.StencilFunc(StencilFunction.Always, 0, 0xFF);
        if (ZFail)
        {
            GL.CullFace(CullFaceMode.Front);                                  // back faces behind the surface: +1
            GL.StencilOp(StencilOp.Keep, StencilOp.IncrWrap, StencilOp.Keep);
            DrawVolumes(light);
            GL.CullFace(CullFaceMode.Back);                                   // front faces behind it: −1
            GL.StencilOp(StencilOp.Keep, StencilOp.DecrWrap, StencilOp.Keep);
            DrawVolumes(light);
        }
        else
        {
            GL.CullFace(CullFaceMode.Back);                                   // front faces in front: +1
            GL.StencilOp(StencilOp.Keep, StencilOp.Keep, StencilOp.IncrWrap);
            DrawVolumes(light);
            GL.CullFace(CullFaceMode.Front);                                  // back faces in front: −1
            GL.StencilOp(StencilOp.Keep, StencilOp.Keep, StencilOp.DecrWrap);
            DrawVolumes(light);
            GL.CullFace(CullFaceMode.Back);
        }

        // 3. The light where the count is 0, over the same surfaces (same depths, so Lequal passes).
        GL.ColorMask(true, true, true, true);
        GL.StencilFunc(StencilFunction.Equal, 0, 0xFF);
        GL.StencilOp(StencilOp.Keep, StencilOp.Keep, StencilOp.Keep);
        GL.DepthFunc(DepthFunction.Lequal);
        GL.Enable(EnableCap.Light0);
        stage.DrawFloor();
        stage.DrawCasters();

        GL.DepthFunc(DepthFunction.Less);
        GL.DepthMask(true);
        GL.Disable(EnableCap.StencilTest);
        GL.StencilFunc(StencilFunction.Always, 0, 0xFF);
        ShadowStage.DrawLightMarker(light);
    }

    /// <summary>Every caster's volume: front cap, back cap at infinity, and the silhouette's sides. Each is drawn
    /// under its caster's model matrix with the light taken into model space, so the front cap's vertices are
    /// transformed exactly like the caster's and its depths equal the surface's (no speckles of self-shadow).</summary>
    void DrawVolumes(Vector3 worldLight)
    {
        foreach (var (mesh, model) in casters)
        {
            Vector3 light = Matrix4.MultiplyPoint(Matrix4.Inverse(model), worldLight);
            GL.PushMatrix();
            GL.MultMatrix(model.OpenGL);
            bool[] lit = mesh.FacesTowards(new Vector4(light, 1.0f));
            GL.Begin(PrimitiveType.Triangles);
            for (int t = 0; t < mesh.TriangleCount; t++)
                for (int k = 0; k < 3; k++)
                {
                    Vector3 v = mesh.Vertices[mesh.Triangles[t * 3 + k]];
                    if (lit[t]) GL.Vertex3(v.X, v.Y, v.Z);                            // front cap: the lit side
                    else GL.Vertex4(v.X - light.X, v.Y - light.Y, v.Z - light.Z, 0.0f); // back cap, at infinity
                }
            GL.End();

            // Each silhouette edge a → b (as its lit triangle runs it) becomes the quad b, a, a∞, b∞,
            // which faces out of the volume.
            GL.Begin(PrimitiveType.Quads);
            foreach (var (ia, ib) in mesh.Silhouette(lit))
            {
                Vector3 a = mesh.Vertices[ia], b = mesh.Vertices[ib];
                GL.Vertex3(b.X, b.Y, b.Z);
                GL.Vertex3(a.X, a.Y, a.Z);
                GL.Vertex4(a.X - light.X, a.Y - light.Y, a.Z - light.Z, 0.0f);
                GL.Vertex4(b.X - light.X, b.Y - light.Y, b.Z - light.Z, 0.0f);
            }
            GL.End();
            GL.PopMatrix();
        }
    }

    public override void Shutdown() => stage.Shutdown();
}
