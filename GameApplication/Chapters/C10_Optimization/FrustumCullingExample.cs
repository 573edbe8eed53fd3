using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C10_Optimization;

/// <summary>
/// 1.10.5.2 Frustum Culling: 25 heads on a 5x5 grid 4 units apart, from the book's head at the origin
/// back to z = -16 and out to x = ±8, each drawn only when it is inside the camera's six frustum planes.
/// By default a head is tested as the book tests it, by its centre point alone: the heads at x = ±8 in the
/// front row have their centres just outside the side planes and pop out while half of them is still in
/// view. P switches to a test of each head's bounding sphere (drawn while any of it can be on screen); the
/// <c>frustum-culling-sphere</c> scene starts with it. The map in the corner (not in the book) shows the
/// frustum's side planes and every head, red when culled; the console reports how many are culled whenever
/// that changes.
/// </summary>
public class FrustumCullingExample(bool sphereTest = false) : CameraExample
{
    public const int GridSize = 5;
    public const float Spacing = 4.0f;

    /// <summary>Centres of the heads, row by row from z = -16 to z = 0, each row from x = -8 to 8.</summary>
    public static IReadOnlyList<Vector3> Positions { get; } =
        [.. Enumerable.Range(0, GridSize * GridSize).Select(i =>
            new Vector3((i % GridSize - GridSize / 2) * Spacing, 0f, (i / GridSize - (GridSize - 1)) * Spacing))];

    bool[] visible = new bool[GridSize * GridSize];
    float radius;

    public bool UsePointTest { get; set; } = !sphereTest;
    public int CulledCount { get; private set; } = -1;
    public IReadOnlyList<bool> Visible => visible;

    public override void Initialize()
    {
        base.Initialize();
        // The sphere around the model's box: nothing of the head lies outside it.
        radius = MathF.Max(model.BoundsMin.Length, model.BoundsMax.Length);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        Cull(); // the frustum depends on the aspect ratio
    }

    public override void Update(float dTime)
    {
        base.Update(dTime);
        if (Input.KeyPressed(Key.P)) UsePointTest = !UsePointTest;
        Cull();
    }

    void Cull()
    {
        int culled = 0;
        for (int i = 0; i < Positions.Count; ++i)
        {
            visible[i] = UsePointTest
                ? camera.PointInFrustum(Positions[i])
                : camera.Frustum.ContainsSphere(Positions[i], radius);
            if (!visible[i]) culled++;
        }
        if (culled != CulledCount)
            Console.WriteLine($"{culled} of {Positions.Count} heads culled ({(UsePointTest ? "centre point" : "bounding sphere")} test)");
        CulledCount = culled;
    }

    protected override void RenderModels()
    {
        GL.Color3(1f, 1f, 1f);
        for (int i = 0; i < Positions.Count; ++i)
        {
            if (!visible[i]) continue;
            GL.PushMatrix();
            GL.Translate(Positions[i].X, Positions[i].Y, Positions[i].Z);
            model.Render(true, false);
            GL.PopMatrix();
        }
        CullingMap.Render(Width, Height, camera, model, Positions, visible, frustumPlanes: true,
            new CullingMap.Area(-20f, 20f, -19f, 11f));
    }
}
