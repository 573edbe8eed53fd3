using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C10_Optimization;

/// <summary>
/// 1.10.5.1 Halfspace Culling: the camera scene, but the head is drawn only while its centre (the
/// origin) is on or in front of the plane through the camera; walk past it or turn away and it is
/// culled, and the console says so. The test looks at one point: brush past the head and it vanishes
/// the moment its centre is behind you, though its back half is still beside you on screen. The map in
/// the corner (not in the book) shows the camera plane and the head, red while culled.
/// </summary>
public class HalfspaceCullingExample : CameraExample
{
    /// <summary>Whether the last update culled the head (decided in Update: Render changes nothing).</summary>
    public bool Culled { get; private set; }

    public override void Update(float dTime)
    {
        base.Update(dTime);
        bool culled = Plane.HalfSpace(camera.CameraPlane, new Vector3(0f, 0f, 0f)) < 0;
        // The book prints every frame; once per change keeps the console readable.
        if (culled && !Culled) Console.WriteLine("Green susane culled");
        Culled = culled;
    }

    protected override void RenderModels()
    {
        if (!Culled)
        {
            GL.Color3(1f, 1f, 1f);
            model.Render(true, false);
        }
        CullingMap.Render(Width, Height, camera, model, [new Vector3(0f, 0f, 0f)], [!Culled], frustumPlanes: false,
            new CullingMap.Area(-8f, 8f, -4f, 8f));
    }
}
