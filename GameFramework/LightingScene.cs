using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameFramework;

/// <summary>
/// 1.6.5 Programming Exercises, the test scene: a solid grid, a green torus, a red sphere and a blue cube,
/// unlit, seen by a camera that orbits the origin at 30°/s, 10 units away and 25° up. Every directional,
/// point and spot demo of the section starts as a copy of this scene (the book: "make a new scene for each
/// sub-section"); here they derive from it, its one shared base, and keep its camera (<see cref="LoadCamera"/>)
/// and objects, writing out their own lights.
/// </summary>
public class LightingScene : Game
{
    protected Grid grid = null!;
    protected float cameraAngleX = 0.0f;
    protected float cameraAngleY = -25;
    protected float cameraDistance = 10.0f;

    public override void Initialize()
    {
        grid = new Grid(true);
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height); // the host has set the viewport to the whole window
        float aspect = (float)width / height;
        GL.MatrixMode(MatrixMode.Projection);
        Matrix4 perspective = Matrix4.Perspective(60.0f, aspect, 0.01f, 1000.0f);
        GL.LoadMatrix(perspective.OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime)
    {
        cameraAngleX += 30f * dTime;
    }

    public override void Render()
    {
        LoadCamera();
        grid.Render();
        RenderTorus();
        RenderSphere();
        RenderCube();
    }

    /// <summary>The orbiting view: the eye on a sphere around the origin (<c>cameraAngleX</c> degrees around Y,
    /// 0 looking from -Z; <c>cameraAngleY</c> of pitch, negative above the floor), loaded with
    /// <c>Matrix4.LookAt</c>.</summary>
    protected void LoadCamera()
    {
        float ax = cameraAngleX * MathF.PI / 180.0f, ay = cameraAngleY * MathF.PI / 180.0f;
        Vector3 eyePos = new(cameraDistance * -MathF.Sin(ax) * MathF.Cos(ay), cameraDistance * -MathF.Sin(ay),
            -cameraDistance * MathF.Cos(ax) * MathF.Cos(ay));
        Matrix4 lookAt = Matrix4.LookAt(eyePos, new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);
    }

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
