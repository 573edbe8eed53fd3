using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>The steps of 1.6.5.3 Spot Light.</summary>
public enum SpotLightStep
{
    /// <summary>A yellow point light at (0, 3, 3) over a floor subdivided 8 times.</summary>
    PointLight,
    /// <summary>Cutoff 15°, exponent 5, pointing down: one soft yellow blob.</summary>
    Cone,
    /// <summary>The same with the light's marker and its direction line.</summary>
    Visualiser,
    /// <summary>The direction changed to (-2, -1, -3) so it lights more than the floor.</summary>
    NewDirection,
    /// <summary>The fix for the drift: the direction (0, -1, 0) set after the view, so it is a world direction
    /// and the blob stays under the light, where the visualiser's line points.</summary>
    WorldDirection,
}

/// <summary>
/// 1.6.5.3 Spot Light. As in the book the spot direction is set in Initialize, where it is an eye-space
/// direction ("down" for the pitched camera): the blob is not under the marker's line and circles as the
/// camera orbits — the drift the book points out. The last step sets it after the view instead.
/// </summary>
public sealed class SpotLightScene(SpotLightStep step) : LightingScene
{
    static readonly float[] yellow = [1f, 1f, 0f, 1f];
    static readonly float[] white = [1f, 1f, 1f, 1f];
    static readonly float[] black = [0f, 0f, 0f, 1f];
    readonly float[] pos = [0f, 3f, 3f, 1f];
    readonly float[] direction = step == SpotLightStep.NewDirection ? [-2f, -1f, -3f] : [0f, -1f, 0f];

    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Diffuse, yellow);
        GL.Light(LightName.Light0, LightParameter.Ambient, black);
        GL.Light(LightName.Light0, LightParameter.Specular, white);
        if (step >= SpotLightStep.Cone)
        {
            GL.Light(LightName.Light0, LightParameter.SpotCutoff, 15f);
            GL.Light(LightName.Light0, LightParameter.SpotExponent, 5f);
            if (step != SpotLightStep.WorldDirection)
                GL.Light(LightName.Light0, LightParameter.SpotDirection, direction);
        }
    }

    public override void Render()
    {
        LoadCamera();
        GL.Light(LightName.Light0, LightParameter.Position, pos);
        if (step == SpotLightStep.WorldDirection)
            GL.Light(LightName.Light0, LightParameter.SpotDirection, direction);
        grid.Render(8);
        if (step >= SpotLightStep.Visualiser) RenderVisualiser();
        RenderTorus();
        RenderSphere();
        RenderCube();
    }

    /// <summary>A small unlit yellow sphere at the light and a line along its (world-space) direction,
    /// 5 units inside the 0.25 scale, so 1.25 units long.</summary>
    void RenderVisualiser()
    {
        GL.Disable(EnableCap.Lighting);
        GL.PushMatrix();
        GL.Translate(pos[0], pos[1], pos[2]);
        GL.Scale(0.25f, 0.25f, 0.25f);
        GL.Color3(1f, 1f, 0f);
        Primitives.DrawSphere();
        GL.Begin(PrimitiveType.Lines);
        GL.Vertex3(0f, 0f, 0f);
        float len = MathF.Sqrt(direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
        GL.Vertex3(direction[0] / len * 5.0f, direction[1] / len * 5f, direction[2] / len * 5f);
        GL.End();
        GL.PopMatrix();
        GL.Enable(EnableCap.Lighting);
    }
}
