using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C10_Optimization;

/// <summary>
/// Not in the book: a top-down map in the top-right corner of the culling scenes, so what the test decided can
/// be seen. It draws every head from above, green when the test let it through and red when it was culled, the
/// camera as a white arrow, and the test's planes as yellow lines: the camera plane (1.10.5.1), or the left and
/// right planes of the frustum (1.10.5.2). North is -Z, east +X; <paramref name="area"/> says which part of the ground it shows.
/// It uses the 1.5 and 1.6 tools only (viewport, scissor, ortho, matrix stack) and leaves GL as it found it.
/// </summary>
public static class CullingMap
{
    /// <summary>The ground the map shows: x from Left to Right, z from Far (top) to Near (bottom), 4:3.</summary>
    public readonly record struct Area(float Left, float Right, float Far, float Near);

    /// <summary>The map's viewport in window pixels (bottom-left origin, as GL.Viewport takes it).</summary>
    public static (int X, int Y, int Width, int Height) Viewport(int width, int height)
    {
        int w = width * 3 / 10, h = w * 3 / 4, margin = width / 80;
        return (width - w - margin, height - h - margin, w, h);
    }

    /// <summary>Draws the map for a camera and the heads at <paramref name="positions"/>; <paramref name="drawn"/>[i]
    /// says whether the test kept head i.</summary>
    /// <param name="area">The part of the ground to show.</param>
    public static void Render(int width, int height, Camera camera, OBJModel model,
        IReadOnlyList<Vector3> positions, IReadOnlyList<bool> drawn, bool frustumPlanes, Area area)
    {
        var (x, y, w, h) = Viewport(width, height);
        GL.PushAttrib(AttribMask.EnableBit | AttribMask.ViewportBit | AttribMask.ScissorBit | AttribMask.ColorBufferBit
            | AttribMask.CurrentBit | AttribMask.LineBit);
        GL.Viewport(x, y, w, h);
        GL.Scissor(x, y, w, h);
        GL.Enable(EnableCap.ScissorTest);
        GL.ClearColor(0.12f, 0.12f, 0.14f, 1f);
        GL.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
        GL.Disable(EnableCap.Lighting);
        GL.Disable(EnableCap.DepthTest);
        GL.Disable(EnableCap.CullFace);

        GL.MatrixMode(MatrixMode.Projection);
        GL.PushMatrix();
        GL.LoadIdentity();
        GL.Ortho(area.Left, area.Right, -area.Near, -area.Far, -50, 50); // screen up is -Z
        GL.MatrixMode(MatrixMode.Modelview);
        GL.PushMatrix();
        GL.LoadIdentity();
        GL.Rotate(90f, 1f, 0f, 0f); // look straight down: world -Z becomes screen up

        // The heads, seen from above in the colour of the test's verdict.
        for (int i = 0; i < positions.Count; ++i)
        {
            if (drawn[i]) GL.Color3(0.2f, 0.9f, 0.2f);
            else GL.Color3(0.95f, 0.15f, 0.15f);
            GL.PushMatrix();
            GL.Translate(positions[i].X, positions[i].Y, positions[i].Z);
            model.Render(false, false);
            GL.PopMatrix();
        }

        // The test's planes where they cut the ground, from the camera's forward and right axes.
        Vector3 eye = camera.CameraPosition;
        Vector3 forward = Flat(Matrix4.MultiplyVector(camera.World, new Vector3(0, 0, -1)));
        Vector3 right = Flat(Matrix4.MultiplyVector(camera.World, new Vector3(1, 0, 0)));
        GL.LineWidth(2f);
        GL.Color3(1f, 0.85f, 0.1f);
        GL.Begin(PrimitiveType.Lines);
        if (frustumPlanes)
        {
            float tanHalf = MathF.Tan(camera.FieldOfView * MathF.PI / 360f) * camera.Aspect;
            foreach (float side in new[] { -1f, 1f })
            {
                Vector3 edge = forward + right * (side * tanHalf);
                GL.Vertex3(eye.X, 0f, eye.Z);
                GL.Vertex3(eye.X + edge.X * 60f, 0f, eye.Z + edge.Z * 60f);
            }
        }
        else
        {
            GL.Vertex3(eye.X - right.X * 60f, 0f, eye.Z - right.Z * 60f);
            GL.Vertex3(eye.X + right.X * 60f, 0f, eye.Z + right.Z * 60f);
        }
        GL.End();

        // The camera: a white arrow along its view.
        GL.Color3(1f, 1f, 1f);
        GL.Begin(PrimitiveType.Triangles);
        Vector3 tip = eye + forward * 1.6f, back = eye - forward * 0.6f;
        GL.Vertex3(tip.X, 0f, tip.Z);
        GL.Vertex3(back.X - right.X * 0.8f, 0f, back.Z - right.Z * 0.8f);
        GL.Vertex3(back.X + right.X * 0.8f, 0f, back.Z + right.Z * 0.8f);
        GL.End();

        GL.MatrixMode(MatrixMode.Projection);
        GL.PopMatrix();
        GL.MatrixMode(MatrixMode.Modelview);
        GL.PopMatrix();
        GL.PopAttrib();
    }

    static Vector3 Flat(Vector3 v)
    {
        var flat = new Vector3(v.X, 0f, v.Z);
        return flat.Length > 1e-6f ? Vector3.Normalize(flat) : new Vector3(0, 0, -1);
    }
}
