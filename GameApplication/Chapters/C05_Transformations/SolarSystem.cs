using GameFramework;
using OpenTK.Graphics.OpenGL;
using static GameApplication.Chapters.C05_Transformations.SolarSystemLayout;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.11 Solar System with OpenGL's matrices only: a grid, one stationary sun, two planets circling it,
/// each with a moon circling the planet. To circle something, rotate after translating ("STR, not SRT"):
/// the calls are Rotate(orbit), Translate(radius), so the body is moved out and then swung round its
/// parent. A moon is pushed inside its planet's frame, but outside the planet's own Scale, so the
/// planet's size does not shrink the moon's orbit. Orbits and sizes: <see cref="SolarSystemLayout"/>.
/// The projection is set in Resize ("what goes where", 1.5.12), the view every frame.
/// </summary>
public sealed class SolarSystem : MatrixScene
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
        GL.LoadIdentity();
        Perspective(60.0f, (float)width / (float)height, 0.01f, 1000.0f);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime) => seconds += dTime;

    public override void Render()
    {
        GL.LoadIdentity();
        LookAt(10.0f, 5.0f, 15.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();

        GL.PushMatrix(); // the sun's frame
        GL.Translate(SunX, SunY, SunZ);
        GL.PushMatrix();
        GL.Scale(SunSize, SunSize, SunSize);
        GL.Color3(1.0f, 1.0f, 0.0f);
        Primitives.DrawSphere(SunDivisions);
        GL.PopMatrix();

        foreach (var (planet, moon) in Planets)
        {
            GL.PushMatrix(); // the planet's frame, relative to the sun
            GL.Rotate(planet.AngleAt(seconds), 0.0f, 1.0f, 0.0f);
            GL.Translate(planet.Radius, 0.0f, 0.0f);
            DrawBody(planet);

            GL.PushMatrix(); // the moon, relative to the planet
            GL.Rotate(moon.AngleAt(seconds), 0.0f, 1.0f, 0.0f);
            GL.Translate(moon.Radius, 0.0f, 0.0f);
            DrawBody(moon);
            GL.PopMatrix();

            GL.PopMatrix();
        }
        GL.PopMatrix();
    }

    static void DrawBody(Orbit body)
    {
        GL.PushMatrix();
        GL.Scale(body.Size, body.Size, body.Size);
        GL.Color3(body.R, body.G, body.B);
        Primitives.DrawSphere(PlanetDivisions);
        GL.PopMatrix();
    }
}
