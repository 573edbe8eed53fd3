using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C07_BlendingAndFog;

/// <summary>How the two crossing planes are drawn.</summary>
public enum IntersectingOrder
{
    /// <summary>The whole blue plane, then the whole green one.</summary>
    BlueFirst,
    /// <summary>The whole green plane, then the whole blue one.</summary>
    GreenFirst,
    /// <summary>Each plane cut in two along the line where they cross, the four halves drawn far to near.</summary>
    Split,
}

/// <summary>
/// 1.7.1.3 Issues, "intersecting alpha": a blue and a green translucent plane cross each other along the Y
/// axis. Whichever whole plane is drawn first writes depth over its whole area, so the half of the second
/// plane that lies behind it is rejected: with blue first, the green half behind blue does not show through
/// it; with green first, the blue half behind green does not. No order of the two whole planes is right
/// ("don't ever have two transparent objects cross each other"). Splitting the planes where they cross
/// gives four halves that can be sorted, and drawn far to near every half shows through the one before it.
/// </summary>
public sealed class IntersectingAlpha(IntersectingOrder order = IntersectingOrder.BlueFirst) : Game
{
    public static readonly Vector3 Eye = new(4f, 3f, -5f), Target = new(0f, 0.8f, 0f);

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        Matrix4 perspective = Matrix4.Perspective(60.0f, width / (float)height, 0.01f, 1000.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Render()
    {
        Matrix4 lookAt = Matrix4.LookAt(Eye, Target, new Vector3(0f, 1f, 0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);
        GL.Disable(EnableCap.DepthTest);
        new Grid(true).Render();
        GL.Enable(EnableCap.DepthTest);

        // Blue in the plane z = 0, green in the plane x = 0: they cross along the Y axis.
        switch (order)
        {
            case IntersectingOrder.BlueFirst:
                BluePlane(-1.5f, 1.5f);
                GreenPlane(-1.5f, 1.5f);
                break;
            case IntersectingOrder.GreenFirst:
                GreenPlane(-1.5f, 1.5f);
                BluePlane(-1.5f, 1.5f);
                break;
            case IntersectingOrder.Split:
                // The four halves, sorted by their centres' distance from the eye and drawn far to near.
                var halves = new (Vector3 Centre, Action Draw)[]
                {
                    (new Vector3(0f, 1f, 0.75f), () => GreenPlane(0f, 1.5f)),
                    (new Vector3(-0.75f, 1f, 0f), () => BluePlane(-1.5f, 0f)),
                    (new Vector3(0.75f, 1f, 0f), () => BluePlane(0f, 1.5f)),
                    (new Vector3(0f, 1f, -0.75f), () => GreenPlane(-1.5f, 0f)),
                };
                foreach (var half in halves.OrderByDescending(h => Vector3.Distance(Eye, h.Centre)))
                    half.Draw();
                break;
        }
    }

    /// <summary>The blue plane z = 0 from x = <paramref name="left"/> to <paramref name="right"/>, 2 high.</summary>
    static void BluePlane(float left, float right)
    {
        GL.Color4(0f, 0f, 1f, 0.5f);
        GL.Begin(PrimitiveType.Quads);
        GL.Vertex3(left, 0f, 0f); GL.Vertex3(right, 0f, 0f); GL.Vertex3(right, 2f, 0f); GL.Vertex3(left, 2f, 0f);
        GL.End();
    }

    /// <summary>The green plane x = 0 from z = <paramref name="near"/> to <paramref name="far"/>, 2 high.</summary>
    static void GreenPlane(float near, float far)
    {
        GL.Color4(0f, 1f, 0f, 0.5f);
        GL.Begin(PrimitiveType.Quads);
        GL.Vertex3(0f, 0f, near); GL.Vertex3(0f, 0f, far); GL.Vertex3(0f, 2f, far); GL.Vertex3(0f, 2f, near);
        GL.End();
    }
}
