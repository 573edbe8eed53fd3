using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C07_BlendingAndFog;

/// <summary>
/// 1.7.2 Fog: a row of lit red cubes receding from the camera over a large floor, with fog the colour of
/// the sky (CadetBlue) so distant things fade into it. The book gives no demo and no values; these are the
/// companion's: Linear from 5 to 35 units, Exp with density 0.06, Exp2 with density 0.03 (so its curve crosses the linear one: Exp2 keeps more near the eye
/// and still shows the far cubes that linear fog has swallowed beyond 35 units; at 0.05 the two looked alike). Fog start and end
/// are distances from the eye (not from the near plane, as the book says). With GL's defaults (Exp,
/// density 1, black) everything here would be almost black: e^-8 ≈ 0.0003.
/// </summary>
public sealed class FogScene(FogMode mode) : Game
{
    public const float LinearStart = 5f, LinearEnd = 35f, ExpDensity = 0.06f, Exp2Density = 0.03f;
    public static readonly float[] FogColor = [95 / 255f, 158 / 255f, 160 / 255f, 1f]; // CadetBlue, as the clear colour

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0.3f, 1f, 1f, 0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { .3f, .3f, .3f, 1f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new float[] { .7f, .7f, .7f, 1f });
        GL.Enable(EnableCap.Normalize); // the cubes are scaled
        GL.Enable(EnableCap.ColorMaterial);
        GL.ColorMaterial(MaterialFace.FrontAndBack, ColorMaterialParameter.AmbientAndDiffuse);

        SetFog(mode);
    }

    /// <summary>Turns fog on with this scene's colour and the mode's parameters.</summary>
    public static void SetFog(FogMode mode)
    {
        GL.Enable(EnableCap.Fog);
        GL.Fog(FogParameter.FogMode, (int)mode);
        GL.Fog(FogParameter.FogColor, FogColor);
        switch (mode)
        {
            case FogMode.Linear:
                GL.Fog(FogParameter.FogStart, LinearStart);
                GL.Fog(FogParameter.FogEnd, LinearEnd);
                break;
            case FogMode.Exp:
                GL.Fog(FogParameter.FogDensity, ExpDensity);
                break;
            case FogMode.Exp2:
                GL.Fog(FogParameter.FogDensity, Exp2Density);
                break;
            default:
                throw new ArgumentException($"fog mode {mode} is not Linear, Exp or Exp2", nameof(mode));
        }
    }

    /// <summary>The fog factor f at eye distance <paramref name="z"/> (1 = no fog); colour = f·C + (1 − f)·fog.</summary>
    public static float FogFactor(FogMode mode, float z) => Math.Clamp(mode switch
    {
        FogMode.Linear => (LinearEnd - z) / (LinearEnd - LinearStart),
        FogMode.Exp => MathF.Exp(-ExpDensity * z),
        FogMode.Exp2 => MathF.Exp(-(Exp2Density * z) * (Exp2Density * z)),
        _ => throw new ArgumentException($"fog mode {mode} is not Linear, Exp or Exp2", nameof(mode)),
    }, 0f, 1f);

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        Matrix4 perspective = Matrix4.Perspective(60.0f, width / (float)height, 0.01f, 1000.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    /// <summary>Cube centres: two columns, 4 units apart in depth, from 8 to 48 units in front of the camera.</summary>
    public static IEnumerable<Vector3> CubeCenters() =>
        Enumerable.Range(0, 11).Select(i => new Vector3(i % 2 == 0 ? -1.5f : 1.5f, 0.6f, 2f - 4f * i));

    public const float CubeScale = 0.6f;
    public static readonly Vector3 Eye = new(0f, 3f, 10f);

    public override void Render()
    {
        Matrix4 lookAt = Matrix4.LookAt(Eye, new Vector3(0f, 0f, -20f), new Vector3(0f, 1f, 0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        // A floor 100 units wide, split into small quads so the fog changes smoothly across it.
        GL.Color3(0.4f, 0.4f, 0.4f);
        Primitives.DrawPlane(50f, 0f, 5);

        GL.Color3(0.9f, 0.1f, 0.1f);
        foreach (var center in CubeCenters())
        {
            GL.PushMatrix();
            GL.Translate(center.X, center.Y, center.Z);
            GL.Scale(CubeScale, CubeScale, CubeScale);
            Primitives.Cube();
            GL.PopMatrix();
        }
    }
}
