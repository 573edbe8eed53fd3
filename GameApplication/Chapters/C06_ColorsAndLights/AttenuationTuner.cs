using GameFramework;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>
/// 1.6.5.2 "Finding good attenuation", the optional tool: the point light scene, tessellated finely, with
/// the three attenuation factors changed from the keyboard while held (the first key of each pair lowers,
/// the second raises): Q/W, A/S, Z/X by 0.001 for constant, linear, quadratic; E/R, D/F, C/V by 0.01;
/// T/Y, G/H, B/N by 0.1; P sets all three to 0. The book shows the values in the window title; here three
/// unlit bars in the top-left corner show them (constant, linear, quadratic; full width = 1). The point light is
/// the point light sample's last step, written out here in full.
/// </summary>
public sealed class AttenuationTuner : LightingScene
{
    static readonly float[] yellow = [1f, 1f, 0f, 1f];
    static readonly float[] white = [1f, 1f, 1f, 1f];
    static readonly float[] black = [0f, 0f, 0f, 1f];
    readonly float[] position = [0.5f, 1f, 0.5f, 1f];
    float constantFactor = 1.0f, linearFactor = 0.0f, quadraticFactor = 0.0f;

    static readonly (Key Down, Key Up, float Step, int Factor)[] bindings =
    [
        (Key.Q, Key.W, 0.001f, 0), (Key.A, Key.S, 0.001f, 1), (Key.Z, Key.X, 0.001f, 2),
        (Key.E, Key.R, 0.01f, 0), (Key.D, Key.F, 0.01f, 1), (Key.C, Key.V, 0.01f, 2),
        (Key.T, Key.Y, 0.1f, 0), (Key.G, Key.H, 0.1f, 1), (Key.B, Key.N, 0.1f, 2),
    ];

    public const string KeyHelp = "Q/W A/S Z/X: constant/linear/quadratic -/+0.001; E/R D/F C/V: ±0.01; T/Y G/H B/N: ±0.1; P: all to 0";

    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Ambient, black);
        GL.Light(LightName.Light0, LightParameter.Diffuse, yellow);
        GL.Light(LightName.Light0, LightParameter.Specular, white);
    }

    public override void Update(float dTime)
    {
        base.Update(dTime);
        foreach (var (down, up, step, factor) in bindings)
        {
            float change = (Input.KeyDown(up) ? step : 0) - (Input.KeyDown(down) ? step : 0);
            if (change == 0) continue;
            // Negative factors are meaningless (and GL rejects them), so stop at 0.
            if (factor == 0) constantFactor = Math.Max(0, constantFactor + change);
            else if (factor == 1) linearFactor = Math.Max(0, linearFactor + change);
            else quadraticFactor = Math.Max(0, quadraticFactor + change);
        }
        if (Input.KeyDown(Key.P)) constantFactor = linearFactor = quadraticFactor = 0;
    }

    public override void Render()
    {
        GL.Light(LightName.Light0, LightParameter.ConstantAttenuation, constantFactor);
        GL.Light(LightName.Light0, LightParameter.LinearAttenuation, linearFactor);
        GL.Light(LightName.Light0, LightParameter.QuadraticAttenuation, quadraticFactor);
        LoadCamera();
        GL.Light(LightName.Light0, LightParameter.Position, position);
        grid.Render(7);
        RenderTorus(0.2f, 0.8f, 24, 48);
        RenderSphere(4);
        RenderCube();
        RenderReadout();
    }

    /// <summary>Three bars over the scene in pixel coordinates: red constant, green linear, blue quadratic.</summary>
    void RenderReadout()
    {
        GL.Disable(EnableCap.Lighting);
        GL.Disable(EnableCap.DepthTest);
        GL.MatrixMode(MatrixMode.Projection);
        GL.PushMatrix();
        GL.LoadIdentity();
        GL.Ortho(0, Width, Height, 0, -1, 1);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.PushMatrix();
        GL.LoadIdentity();
        float[] values = [constantFactor, linearFactor, quadraticFactor];
        for (int i = 0; i < 3; ++i)
        {
            GL.Color3(i == 0 ? 1f : 0f, i == 1 ? 1f : 0f, i == 2 ? 1f : 0f);
            float left = 8, top = 8 + i * 10, right = left + 150 * Math.Min(values[i], 1.5f);
            GL.Begin(PrimitiveType.Quads);
            GL.Vertex2(left, top);
            GL.Vertex2(left, top + 6);
            GL.Vertex2(right, top + 6);
            GL.Vertex2(right, top);
            GL.End();
        }
        GL.PopMatrix();
        GL.MatrixMode(MatrixMode.Projection);
        GL.PopMatrix();
        GL.MatrixMode(MatrixMode.Modelview);
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Lighting);
    }
}
