using Math_Implementation;
using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>
/// 1.6.4.5 Moving and Rotating, perspective lights: a white spot light set while the modelview is the
/// identity, at the eye (0, 0, 0, 1) pointing down the view (the default spot direction (0, 0, -1)), and only
/// then the view multiplied on (<c>GL.MultMatrix(lookAt)</c>). Like car headlights it stays fixed to the
/// camera: as the camera orbits, the pool of light stays in the middle of the screen.
/// </summary>
public sealed class HeadlightScene : LightingScene
{
    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { 0f, 0f, 0f, 1f });
        GL.Light(LightName.Light0, LightParameter.SpotCutoff, 20f);
        GL.Light(LightName.Light0, LightParameter.SpotExponent, 2f);
    }

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        float[] pos = [0, 0, 0, 1];
        GL.Light(LightName.Light0, LightParameter.Position, pos);
        GL.Light(LightName.Light0, LightParameter.SpotDirection, new float[] { 0f, 0f, -1f });
        float ax = cameraAngleX * MathF.PI / 180.0f, ay = cameraAngleY * MathF.PI / 180.0f;
        Vector3 eyePosition = new(cameraDistance * -MathF.Sin(ax) * MathF.Cos(ay), cameraDistance * -MathF.Sin(ay),
            -cameraDistance * MathF.Cos(ax) * MathF.Cos(ay));
        Matrix4 lookAt = Matrix4.LookAt(eyePosition, new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        GL.MultMatrix(lookAt.OpenGL);
        grid.Render(6);
        RenderTorus();
        RenderSphere();
        RenderCube();
    }
}

/// <summary>
/// 1.6.4.5 Moving and Rotating, dynamic lights: a flashlight held in a hand. A body (a cube) turns on the
/// spot, its arm swings up and down, and the light is positioned inside the flashlight's matrices, so the
/// parent transforms carry it: position (0, 0, 0, 1) and spot direction (0, 0, 1) in the flashlight's own
/// space. The body stands between the camera and the objects and turns left and right while the arm
/// swings up and down, so the pool sweeps over the floor and the objects.
/// The body parts are cubes drawn through <c>GL.Scale</c>, which scales their normals too (1.6.8): the arm's
/// top face, squeezed to 0.15, gets a normal 1/0.15 ≈ 6.7 long and lights up white. <c>GL.Enable(EnableCap.Normalize)</c>
/// makes GL rescale every normal to unit length after the modelview; with <c>normalize</c> false the scene shows
/// that pitfall.
/// </summary>
public sealed class FlashlightScene(bool normalize = true) : LightingScene
{
    float bodyAngle = 0.0f;
    float time = 0.0f;

    public override void Initialize()
    {
        base.Initialize();
        cameraAngleX = 70; // from the side, so the body does not hide its light; Update does not turn it
        if (normalize) GL.Enable(EnableCap.Normalize); // the body parts are scaled
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { 0f, 0f, 0f, 1f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new float[] { 1f, 1f, 0.8f, 1f });
        GL.Light(LightName.Light0, LightParameter.SpotCutoff, 20f);
        GL.Light(LightName.Light0, LightParameter.SpotExponent, 4f);
        // A dim fill light from above and behind the camera, so the dark parts of the scene (and the body) still show.
        GL.Enable(EnableCap.Light1);
        GL.Light(LightName.Light1, LightParameter.Diffuse, new float[] { 0.35f, 0.35f, 0.35f, 1f });
    }

    public override void Update(float dTime)
    {
        time += dTime;
        bodyAngle = 40f * MathF.Sin(time * 0.5f);
    }

    float ArmAngle => 35f + 15f * MathF.Sin(time * 1.3f);

    public override void Render()
    {
        LoadCamera();
        GL.Light(LightName.Light1, LightParameter.Position, new float[] { -0.8f, 1f, -0.3f, 0f });
        // The light is placed first, so everything drawn after it in this frame sees where it is now.
        GL.PushMatrix(); // torso
        GL.Translate(0.5f, 1.5f, -4f);
        GL.Rotate(bodyAngle, 0f, 1f, 0f);
        GL.PushMatrix(); // arm, held out from the shoulder
        GL.Translate(0.7f, 1.2f, 0f);
        GL.Rotate(ArmAngle, 1f, 0f, 0f);
        GL.PushMatrix(); // flashlight, at the end of the arm
        GL.Translate(0f, 0f, 1.2f);
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0f, 0f, 0f, 1f });
        GL.Light(LightName.Light0, LightParameter.SpotDirection, new float[] { 0f, 0f, 1f });
        GL.PopMatrix();
        GL.Color3(0.6f, 0.6f, 0.6f);
        GL.Translate(0f, 0f, 0.6f);
        GL.Scale(0.15f, 0.15f, 0.6f);
        Primitives.Cube(); // DrawArm()
        GL.PopMatrix(); // arm
        GL.Scale(0.5f, 1.5f, 0.3f);
        Primitives.Cube(); // DrawTorso()
        GL.PopMatrix(); // torso

        grid.Render(6);
        RenderTorus();
        RenderSphere();
        RenderCube();
    }
}
