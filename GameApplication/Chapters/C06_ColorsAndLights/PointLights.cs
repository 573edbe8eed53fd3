using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>The steps of 1.6.5.2 Point Light, each one of the book's deliberate mistakes or their fix.</summary>
public enum PointLightStep
{
    /// <summary>Position set in Initialize: it is in eye space, one unit above the camera.</summary>
    PositionInInitialize,
    /// <summary>Position set after the view in Render: right place, but the yellow ambient makes mustard.</summary>
    PositionInRender,
    /// <summary>Black ambient: the floor, two big triangles, is nearly black.</summary>
    BlackAmbient,
    /// <summary>The floor split into 4^4 quads shows the light pool; the cube is black.</summary>
    SubdividedFloor,
    /// <summary>The light moved to (0.5, 1, 0.5) so the cube's +X face is lit.</summary>
    CubeLit,
}

/// <summary>
/// 1.6.5.2 Point Light: a yellow positional light at (0, 1, 0), later (0.5, 1, 0.5), in the orbiting test
/// scene. Optional attenuation factors give the section's three attenuation variations.
/// </summary>
public sealed class PointLightScene(PointLightStep step = PointLightStep.CubeLit, float[]? attenuation = null) : LightingScene
{
    static readonly float[] yellow = [1f, 1f, 0f, 1f];
    static readonly float[] white = [1f, 1f, 1f, 1f];
    static readonly float[] black = [0f, 0f, 0f, 1f];
    float[] position = [0f, 1f, 0f, 1f];

    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        bool yellowAmbient = step < PointLightStep.BlackAmbient;
        GL.Light(LightName.Light0, LightParameter.Ambient, yellowAmbient ? yellow : black);
        GL.Light(LightName.Light0, LightParameter.Diffuse, yellow);
        GL.Light(LightName.Light0, LightParameter.Specular, yellowAmbient ? yellow : white);
        if (step >= PointLightStep.CubeLit) position = [0.5f, 1f, 0.5f, 1f];
        if (step == PointLightStep.PositionInInitialize)
            GL.Light(LightName.Light0, LightParameter.Position, position);
        if (attenuation != null)
        {
            GL.Light(LightName.Light0, LightParameter.ConstantAttenuation, attenuation[0]);
            GL.Light(LightName.Light0, LightParameter.LinearAttenuation, attenuation[1]);
            GL.Light(LightName.Light0, LightParameter.QuadraticAttenuation, attenuation[2]);
        }
    }

    public override void Render()
    {
        LoadCamera();
        // A positional light is placed in world space by setting it right after the view matrix.
        if (step != PointLightStep.PositionInInitialize)
            GL.Light(LightName.Light0, LightParameter.Position, position);
        grid.Render(step >= PointLightStep.SubdividedFloor ? 4 : 0);
        RenderTorus();
        RenderSphere();
        RenderCube();
    }
}

/// <summary>
/// 1.6.5.2 Local lights: Light1, a blue light, is positioned inside the sphere's matrices, so it moves with
/// the sphere, and is enabled only while the sphere is drawn. With <c>orbit</c> it circles the sphere at
/// 90°/s (<c>LocalLightSample</c>), shown by a small unlit blue marker, and the sphere is subdivided 5 times
/// so the moving light reads smoothly. Light0 keeps the point light with the huge attenuation (0.01, 0.1, 0):
/// the point light sample's last step, written out here in full.
/// </summary>
public sealed class LocalLightSample(bool orbit = true) : LightingScene
{
    static readonly float[] yellow = [1f, 1f, 0f, 1f];
    static readonly float[] white = [1f, 1f, 1f, 1f];
    static readonly float[] black = [0f, 0f, 0f, 1f];
    static readonly float[] blue = [0f, 0f, 1f, 1f];
    readonly float[] position = [0.5f, 1f, 0.5f, 1f];
    float lightAngle = 0.0f;

    public override void Initialize()
    {
        base.Initialize();
        // Light0: the point light of 1.6.5.2 with the huge attenuation.
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Ambient, black);
        GL.Light(LightName.Light0, LightParameter.Diffuse, yellow);
        GL.Light(LightName.Light0, LightParameter.Specular, white);
        GL.Light(LightName.Light0, LightParameter.ConstantAttenuation, 0.01f);
        GL.Light(LightName.Light0, LightParameter.LinearAttenuation, 0.1f);
        GL.Light(LightName.Light0, LightParameter.QuadraticAttenuation, 0.0f);
        // Light1: the blue local light.
        GL.Light(LightName.Light1, LightParameter.Diffuse, blue);
        GL.Light(LightName.Light1, LightParameter.Ambient, black);
        GL.Light(LightName.Light1, LightParameter.Specular, white);
        GL.Light(LightName.Light1, LightParameter.ConstantAttenuation, 1.0f);
        GL.Light(LightName.Light1, LightParameter.LinearAttenuation, 0.0f);
        GL.Light(LightName.Light1, LightParameter.QuadraticAttenuation, 0.0f);
    }

    public override void Update(float dTime)
    {
        base.Update(dTime);
        if (orbit) lightAngle += 90.0f * dTime;
    }

    public override void Render()
    {
        LoadCamera();
        GL.Light(LightName.Light0, LightParameter.Position, position);
        grid.Render(4);
        RenderTorus();

        GL.Enable(EnableCap.Light1);
        GL.Color3(1.0f, 0.0f, 0.0f);
        GL.PushMatrix();
        GL.Translate(2.5f, 1.0f, -0.5f);
        if (orbit)
        {
            GL.PushMatrix();
            GL.Rotate(lightAngle, 0f, 1f, 0f);
            GL.Translate(-2f, 0f, -2f);
            GL.Light(LightName.Light1, LightParameter.Position, new float[] { 0f, 0f, 0f, 1f });
            // The light's marker: a small unlit blue sphere where the light is.
            GL.Disable(EnableCap.Lighting);
            GL.Scale(0.25f, 0.25f, 0.25f);
            GL.Color3(0f, 0f, 1f);
            Primitives.DrawSphere();
            GL.Enable(EnableCap.Lighting);
            GL.PopMatrix();
            Primitives.DrawSphere(5);
        }
        else
        {
            GL.Light(LightName.Light1, LightParameter.Position, new float[] { -2f, 0f, -2f, 1f });
            Primitives.DrawSphere();
        }
        GL.PopMatrix();
        GL.Disable(EnableCap.Light1);

        RenderCube();
    }
}
