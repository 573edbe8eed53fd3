using Math_Implementation;
using GameFramework;
using OpenTK.Graphics.OpenGL;
using Grid = GameApplication.Chapters.C05_Transformations.Grid;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>
/// 1.6.5 Programming Exercises, the test scene: a solid grid, a green torus, a red sphere and a blue cube,
/// unlit, seen by a camera that orbits the origin at 30°/s, 10 units away and 25° up. Every directional,
/// point and spot demo of the section starts as a copy of this scene; here they derive from it and keep its
/// camera and objects.
/// </summary>
public class LightingScene : Game
{
    protected Grid grid = null!;
    protected float cameraAngleX = 0.0f;
    protected float cameraAngleY = -25;
    protected float cameraDistance = 10.0f;

    /// <summary>Whether <see cref="Update"/> turns the camera (the Dynamic Lights demo stops it).</summary>
    protected bool orbitCamera = true;

    public override void Initialize()
    {
        grid = new Grid(true);
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        View.LoadPerspective(60.0f, (float)width / height, 0.01f, 1000.0f);
    }

    public override void Update(float dTime)
    {
        if (orbitCamera) cameraAngleX += 30f * dTime;
    }

    public override void Render()
    {
        LoadCamera();
        grid.Render();
        RenderTorus();
        RenderSphere();
        RenderCube();
    }

    /// <summary>The orbiting view: <c>Matrix4.LookAt(eye, origin, up)</c> loaded into the modelview.</summary>
    protected void LoadCamera() =>
        View.LoadLookAt(View.OrbitEye(cameraAngleX, cameraAngleY, cameraDistance), new Vector3(0, 0, 0), new Vector3(0, 1, 0));

    // The objects, at the book's positions. The colours only show while lighting is off (or with
    // ColorMaterial): a lit object takes its colour from the material.
    protected static void RenderTorus(float ringRadius = 0.2f, float tubeRadius = 0.8f, int numc = 6, int numt = 12)
    {
        GL.PushMatrix();
        GL.Color3(0.0f, 1.0f, 0.0f);
        GL.Translate(0.0f, 2.5f, -2f);
        Primitives.Torus(ringRadius, tubeRadius, numc, numt);
        GL.PopMatrix();
    }

    protected static void RenderSphere(int ndiv = 2)
    {
        GL.PushMatrix();
        GL.Color3(1.0f, 0.0f, 0.0f);
        GL.Translate(2.5f, 1.0f, -0.5f);
        Primitives.DrawSphere(ndiv);
        GL.PopMatrix();
    }

    protected static void RenderCube()
    {
        GL.PushMatrix();
        GL.Color3(0.0f, 0.0f, 1.0f);
        GL.Translate(-1f, 0.5f, 0.5f);
        Primitives.Cube();
        GL.PopMatrix();
    }
}

/// <summary>1.6.5 The first version of the test scene: the same objects seen by a fixed camera at (0, 5, 10).</summary>
public sealed class StaticLightingScene : LightingScene
{
    public override void Update(float dTime) { }

    public override void Render()
    {
        View.LoadLookAt(new Vector3(0, 5, 10), new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        grid.Render();
        RenderTorus();
        RenderSphere();
        RenderCube();
    }
}
