using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.1 State functions: "good practice to print out the Vendor, Renderer and Version strings on
/// separate lines in your Initialize function". Then a few numeric and enable states are queried with
/// GetFloat / IsEnabled, and the book's "if a point was small, make it big" snippet decides the size of
/// the one point drawn at the centre.
/// </summary>
public sealed class StateQueries : Game
{
    public override void Initialize()
    {
        Console.WriteLine(GL.GetString(StringName.Vendor));
        Console.WriteLine(GL.GetString(StringName.Renderer));
        Console.WriteLine(GL.GetString(StringName.Version));

        // Numeric states have one getter per type; enable caps have IsEnabled.
        Console.WriteLine($"point size {GL.GetFloat(GetPName.PointSize)}, line width {GL.GetFloat(GetPName.LineWidth)}");
        Console.WriteLine($"culling {(GL.IsEnabled(EnableCap.CullFace) ? "on" : "off")}, " +
                          $"texturing {(GL.IsEnabled(EnableCap.Texture2D) ? "on" : "off")}, " +
                          $"blending {(GL.IsEnabled(EnableCap.Blend) ? "on" : "off")}");
    }

    public override void Render()
    {
        // If a point was small, make it big (the default size is 1, so this draws a 1-px point).
        float oldSize = GL.GetFloat(GetPName.PointSize);
        if (oldSize < 1.0f)
            GL.PointSize(5.0f);
        else
            GL.PointSize(1.0f);

        GL.Begin(PrimitiveType.Points);
        GL.Vertex3(0.0f, 0.0f, 0.0f);
        GL.End();
    }
}
