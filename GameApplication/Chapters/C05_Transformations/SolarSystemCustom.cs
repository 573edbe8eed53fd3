using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using static GameApplication.Chapters.C05_Transformations.SolarSystemLayout;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.11 Solar System with our own matrices only: every transform is a Matrix4 and the hierarchy is our
/// <see cref="MatrixStack"/>; GL only receives finished matrices with GL.LoadMatrix. A planet's model
/// matrix is R_orbit · T(radius), the moon's is multiplied onto the planet's before the planet's scale,
/// and each body's scale is multiplied last (applied first). Same layout as <see cref="SolarSystem"/>,
/// so the pictures are equal.
/// </summary>
public sealed class SolarSystemCustom : MatrixScene
{
    Grid grid = null!;
    float seconds;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Matrix4.Perspective(60.0f, (float)width / (float)height, 0.01f, 1000.0f).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime) => seconds += dTime;

    public override void Render()
    {
        var stack = new MatrixStack();
        stack.Load(Matrix4.LookAt(new Vector3(10.0f, 5.0f, 15.0f), new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f)));
        GL.LoadMatrix(stack.OpenGL);
        grid.Render();

        stack.Push(); // the sun's frame
        stack.Mul(Matrix4.Translate(new Vector3(SunX, SunY, SunZ)));
        stack.Push();
        stack.Mul(Matrix4.Scale(new Vector3(SunSize, SunSize, SunSize)));
        GL.LoadMatrix(stack.OpenGL);
        GL.Color3(1.0f, 1.0f, 0.0f);
        Primitives.DrawSphere(SunDivisions);
        stack.Pop();

        foreach (var (planet, moon) in Planets)
        {
            stack.Push(); // the planet's frame, relative to the sun
            stack.Mul(OrbitMatrix(planet));
            DrawBody(stack, planet);

            stack.Push(); // the moon, relative to the planet
            stack.Mul(OrbitMatrix(moon));
            DrawBody(stack, moon);
            stack.Pop();

            stack.Pop();
        }
        stack.Pop();
    }

    // Translate out, then rotate about the parent: R * T ("STR", read right to left).
    Matrix4 OrbitMatrix(Orbit body) =>
        Matrix4.AngleAxis(body.AngleAt(seconds), 0.0f, 1.0f, 0.0f) * Matrix4.Translate(new Vector3(body.Radius, 0.0f, 0.0f));

    static void DrawBody(MatrixStack stack, Orbit body)
    {
        stack.Push();
        stack.Mul(Matrix4.Scale(new Vector3(body.Size, body.Size, body.Size)));
        GL.LoadMatrix(stack.OpenGL);
        GL.Color3(body.R, body.G, body.B);
        Primitives.DrawSphere(PlanetDivisions);
        stack.Pop();
    }
}
