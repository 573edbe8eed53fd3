using Math_Implementation;
using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C06_ColorsAndLights;

// 1.6.5.1 Directional Light: "make a new scene for each sub-section". The book copies the orbiting test scene
// of 1.6.5 for each; here each derives from it (LightingScene, the one shared base of the section: floor, camera,
// objects, said in its header) and writes out in full what the sub-section adds: lighting on and its lights. The lights are configured in Initialize, where the modelview is the
// identity, so their directions are in eye space: they turn with the camera and the floor keeps one colour
// all orbit. The book's `white` array is {0,0,0,1} (black); with the default black material specular it makes
// no difference, and the companion writes the white it names.

/// <summary>1.6.5.1 Adding one light: a blue directional light from the upper front.</summary>
public sealed class DirectionalOneLight : LightingScene
{
    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);

        float[] white = [1f, 1f, 1f, 1f];
        float[] blue = [0f, 0f, 1f, 1f];
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0.0f, 0.5f, 0.5f, 0.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, blue);
        GL.Light(LightName.Light0, LightParameter.Diffuse, blue);
        GL.Light(LightName.Light0, LightParameter.Specular, white);
    }
}

/// <summary>1.6.5.1 Light direction: the same light from below; the floor gets only ambient.</summary>
public sealed class DirectionalLightDirection : LightingScene
{
    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);

        float[] white = [1f, 1f, 1f, 1f];
        float[] blue = [0f, 0f, 1f, 1f];
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0.0f, -0.5f, 0.5f, 0.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, blue);
        GL.Light(LightName.Light0, LightParameter.Diffuse, blue);
        GL.Light(LightName.Light0, LightParameter.Specular, white);
    }
}

/// <summary>1.6.5.1 Two lights: blue from above (Light0) and red from below (Light1).</summary>
public sealed class DirectionalTwoLights : LightingScene
{
    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Enable(EnableCap.Light1);

        float[] white = [1f, 1f, 1f, 1f];
        float[] blue = [0f, 0f, 1f, 1f];
        float[] red = [1f, 0f, 0f, 1f];
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0.0f, 0.5f, 0.5f, 0.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, blue);
        GL.Light(LightName.Light0, LightParameter.Diffuse, blue);
        GL.Light(LightName.Light0, LightParameter.Specular, white);

        GL.Light(LightName.Light1, LightParameter.Position, new float[] { 0.0f, -0.5f, 0.5f, 0.0f });
        GL.Light(LightName.Light1, LightParameter.Ambient, red);
        GL.Light(LightName.Light1, LightParameter.Diffuse, red);
        GL.Light(LightName.Light1, LightParameter.Specular, white);
    }
}

/// <summary>
/// 1.6.5.1 On your own: the two-light scene plus a third, green light (Light2) pointing straight left,
/// (1, 0, 0, 0). Faces turned toward the screen's right take the green; the floor, parallel to it, only gains
/// its ambient.
/// </summary>
public sealed class DirectionalThreeLights : LightingScene
{
    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Enable(EnableCap.Light1);
        GL.Enable(EnableCap.Light2);

        float[] white = [1f, 1f, 1f, 1f];
        float[] blue = [0f, 0f, 1f, 1f];
        float[] red = [1f, 0f, 0f, 1f];
        float[] green = [0f, 1f, 0f, 1f];
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0.0f, 0.5f, 0.5f, 0.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, blue);
        GL.Light(LightName.Light0, LightParameter.Diffuse, blue);
        GL.Light(LightName.Light0, LightParameter.Specular, white);

        GL.Light(LightName.Light1, LightParameter.Position, new float[] { 0.0f, -0.5f, 0.5f, 0.0f });
        GL.Light(LightName.Light1, LightParameter.Ambient, red);
        GL.Light(LightName.Light1, LightParameter.Diffuse, red);
        GL.Light(LightName.Light1, LightParameter.Specular, white);

        // (1,0,0,0) is the direction *toward* the light: it shines from the screen's right, travelling left.
        GL.Light(LightName.Light2, LightParameter.Position, new float[] { 1.0f, 0.0f, 0.0f, 0.0f });
        GL.Light(LightName.Light2, LightParameter.Ambient, green);
        GL.Light(LightName.Light2, LightParameter.Diffuse, green);
        GL.Light(LightName.Light2, LightParameter.Specular, white);
    }
}

/// <summary>
/// 1.6.5.1 Dynamic lights: the three-light scene with the camera standing still while the red light circles
/// vertically (15°/s) and the green one horizontally (30°/s). Their positions are set after the view
/// matrix, so they are world-space directions; two unlit lines at (4, 4, 0) show where each light shines.
/// </summary>
public sealed class DirectionalDynamic : LightingScene
{
    float redAngleX = 0.0f, redAngleY = 0.0f, greenAngleX = 0.0f, greenAngleY = 0.0f;

    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Enable(EnableCap.Light1);
        GL.Enable(EnableCap.Light2);

        float[] white = [1f, 1f, 1f, 1f];
        float[] blue = [0f, 0f, 1f, 1f];
        float[] red = [1f, 0f, 0f, 1f];
        float[] green = [0f, 1f, 0f, 1f];
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0.0f, 0.5f, 0.5f, 0.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, blue);
        GL.Light(LightName.Light0, LightParameter.Diffuse, blue);
        GL.Light(LightName.Light0, LightParameter.Specular, white);
        GL.Light(LightName.Light1, LightParameter.Ambient, red);
        GL.Light(LightName.Light1, LightParameter.Diffuse, red);
        GL.Light(LightName.Light1, LightParameter.Specular, white);
        GL.Light(LightName.Light2, LightParameter.Ambient, green);
        GL.Light(LightName.Light2, LightParameter.Diffuse, green);
        GL.Light(LightName.Light2, LightParameter.Specular, white);
    }

    public override void Update(float dTime)
    {
        //cameraAngleX += 30f * dTime;
        redAngleY += 15.0f * dTime;
        greenAngleX += 30.0f * dTime;
    }

    public override void Render()
    {
        LoadCamera();
        // The book sets these after grid.Render(), so the floor used the previous frame's lights (and the
        // defaults on the first frame); set right after the view, every frame shows the same picture.
        SetMovingLights();
        grid.Render();
        RenderLightDirections();
        RenderTorus();
        RenderSphere();
        RenderCube();
    }

    /// <summary>Where the red and green lights are: on a unit sphere, by the orbit camera's formula.</summary>
    (Vector3 Red, Vector3 Green) LightPositions()
    {
        float rx = redAngleX * MathF.PI / 180.0f, ry = redAngleY * MathF.PI / 180.0f;
        float gx = greenAngleX * MathF.PI / 180.0f, gy = greenAngleY * MathF.PI / 180.0f;
        Vector3 redPosition = new(1 * -MathF.Sin(rx) * MathF.Cos(ry), 1 * -MathF.Sin(ry), -1 * MathF.Cos(rx) * MathF.Cos(ry));
        Vector3 greenPosition = new(1 * -MathF.Sin(gx) * MathF.Cos(gy), 1 * -MathF.Sin(gy), -1 * MathF.Cos(gx) * MathF.Cos(gy));
        return (redPosition, greenPosition);
    }

    /// <summary>Light1 and Light2 set after the view: directions in world space.</summary>
    void SetMovingLights()
    {
        var (redPosition, greenPosition) = LightPositions();
        GL.Light(LightName.Light1, LightParameter.Position, new float[] { redPosition.X, redPosition.Y, redPosition.Z, 0.0f });
        GL.Light(LightName.Light2, LightParameter.Position, new float[] { greenPosition.X, greenPosition.Y, greenPosition.Z, 0.0f });
    }

    /// <summary>The debug lines: from (4, 4, 0) along the direction each light travels.</summary>
    void RenderLightDirections()
    {
        var (redPosition, greenPosition) = LightPositions();
        GL.Disable(EnableCap.Lighting);
        GL.PushMatrix();
        GL.Translate(4f, 4f, 0f);
        GL.Begin(PrimitiveType.Lines);
        Vector3 r = Vector3.Normalize(redPosition);
        Vector3 g = Vector3.Normalize(greenPosition);
        GL.Color3(1f, 0f, 0f);
        GL.Vertex3(0f, 0f, 0f);
        GL.Vertex3(-r.X, -r.Y, -r.Z);
        GL.Color3(0f, 1f, 0f);
        GL.Vertex3(0f, 0f, 0f);
        GL.Vertex3(-g.X, -g.Y, -g.Z);
        GL.End();
        GL.PopMatrix();
        GL.Enable(EnableCap.Lighting);
    }
}

/// <summary>
/// 1.6.5.1 Independently lit objects: the dynamic-lights scene with lights switched per object. The torus is
/// lit only by Light1 (red), the sphere only by Light2 (green), the cube by Light0 (blue) and Light1 recycled
/// as a static purple light; the floor by blue and purple. With <c>fixRed</c> false this is the book's broken
/// intermediate step, where Light1 stays purple and the torus shows purple and blue. The dynamic scene's lights,
/// orbits and debug lines are written out here in full.
/// </summary>
public sealed class DirectionalIndependent(bool fixRed = true) : LightingScene
{
    // The book starts at the dynamic scene's 0s, where both lights shine along +Z, straight away from the still
    // camera: the two debug lines fall on one another end-on, a red dot. These start where the book's screenshot
    // shows them, 3 s into Dynamic Lights (red 45° up its circle, green a quarter round), so the first frame shows
    // both directions.
    float redAngleX = 0.0f, redAngleY = 45.0f, greenAngleX = 90.0f, greenAngleY = 0.0f;

    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Enable(EnableCap.Light1);
        GL.Enable(EnableCap.Light2);

        float[] white = [1f, 1f, 1f, 1f];
        float[] blue = [0f, 0f, 1f, 1f];
        float[] red = [1f, 0f, 0f, 1f];
        float[] green = [0f, 1f, 0f, 1f];
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0.0f, 0.5f, 0.5f, 0.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, blue);
        GL.Light(LightName.Light0, LightParameter.Diffuse, blue);
        GL.Light(LightName.Light0, LightParameter.Specular, white);
        GL.Light(LightName.Light1, LightParameter.Ambient, red);
        GL.Light(LightName.Light1, LightParameter.Diffuse, red);
        GL.Light(LightName.Light1, LightParameter.Specular, white);
        GL.Light(LightName.Light2, LightParameter.Ambient, green);
        GL.Light(LightName.Light2, LightParameter.Diffuse, green);
        GL.Light(LightName.Light2, LightParameter.Specular, white);
    }

    public override void Update(float dTime)
    {
        //cameraAngleX += 30f * dTime;
        redAngleY += 15.0f * dTime;
        greenAngleX += 30.0f * dTime;
    }

    public override void Render()
    {
        float[] red = [1f, 0f, 0f, 1f];
        LoadCamera();
        LightFloor();
        grid.Render();
        if (fixRed)
        {
            // Light1 was left purple by the cube; make it red again for the torus.
            GL.Light(LightName.Light1, LightParameter.Diffuse, red);
            GL.Light(LightName.Light1, LightParameter.Ambient, red);
        }
        SetMovingLights();
        RenderLightDirections();

        // Render torus
        GL.Disable(EnableCap.Light0);
        GL.Disable(EnableCap.Light2);
        GL.Enable(EnableCap.Light1);
        GL.PushMatrix();
        GL.Color3(0.0f, 1.0f, 0.0f);
        GL.Translate(0.0f, 2.5f, -2f);
        Primitives.Torus(0.2f, 0.8f, 6, 12);
        GL.PopMatrix();

        // Render sphere
        GL.Disable(EnableCap.Light1);
        GL.Enable(EnableCap.Light2);
        GL.PushMatrix();
        GL.Color3(1.0f, 0.0f, 0.0f);
        GL.Translate(2.5f, 1.0f, -0.5f);
        Primitives.DrawSphere(1);
        GL.PopMatrix();

        // Render cube
        GL.Disable(EnableCap.Light2);
        GL.Enable(EnableCap.Light1);
        GL.Enable(EnableCap.Light0);
        LightCube();
        GL.PushMatrix();
        GL.Color3(0.0f, 0.0f, 1.0f);
        GL.Translate(-1f, 0.5f, 0.5f);
        Primitives.Cube();
        GL.PopMatrix();
    }

    /// <summary>Light1 recycled for the cube: purple, from a static world direction below and in front.</summary>
    static void LightCube()
    {
        float[] purple = [1f, 0f, 1f, 1f];
        GL.Light(LightName.Light1, LightParameter.Diffuse, purple);
        GL.Light(LightName.Light1, LightParameter.Ambient, purple);
        GL.Light(LightName.Light1, LightParameter.Position, new float[] { 0.0f, -0.5f, -0.5f, 0.0f });
    }

    /// <summary>
    /// The book lets the floor inherit the lights the cube left on in the previous frame (blue and purple),
    /// so its first frame differs. Setting that state here gives every frame the picture the book describes.
    /// </summary>
    void LightFloor()
    {
        GL.Enable(EnableCap.Light0);
        GL.Enable(EnableCap.Light1);
        GL.Disable(EnableCap.Light2);
        LightCube();
    }

    /// <summary>Where the red and green lights are: on a unit sphere, by the orbit camera's formula.</summary>
    (Vector3 Red, Vector3 Green) LightPositions()
    {
        float rx = redAngleX * MathF.PI / 180.0f, ry = redAngleY * MathF.PI / 180.0f;
        float gx = greenAngleX * MathF.PI / 180.0f, gy = greenAngleY * MathF.PI / 180.0f;
        Vector3 redPosition = new(1 * -MathF.Sin(rx) * MathF.Cos(ry), 1 * -MathF.Sin(ry), -1 * MathF.Cos(rx) * MathF.Cos(ry));
        Vector3 greenPosition = new(1 * -MathF.Sin(gx) * MathF.Cos(gy), 1 * -MathF.Sin(gy), -1 * MathF.Cos(gx) * MathF.Cos(gy));
        return (redPosition, greenPosition);
    }

    /// <summary>Light1 and Light2 set after the view: directions in world space.</summary>
    void SetMovingLights()
    {
        var (redPosition, greenPosition) = LightPositions();
        GL.Light(LightName.Light1, LightParameter.Position, new float[] { redPosition.X, redPosition.Y, redPosition.Z, 0.0f });
        GL.Light(LightName.Light2, LightParameter.Position, new float[] { greenPosition.X, greenPosition.Y, greenPosition.Z, 0.0f });
    }

    /// <summary>The debug lines: from (4, 4, 0) along the direction each light travels.</summary>
    void RenderLightDirections()
    {
        var (redPosition, greenPosition) = LightPositions();
        GL.Disable(EnableCap.Lighting);
        GL.PushMatrix();
        GL.Translate(4f, 4f, 0f);
        GL.Begin(PrimitiveType.Lines);
        Vector3 r = Vector3.Normalize(redPosition);
        Vector3 g = Vector3.Normalize(greenPosition);
        GL.Color3(1f, 0f, 0f);
        GL.Vertex3(0f, 0f, 0f);
        GL.Vertex3(-r.X, -r.Y, -r.Z);
        GL.Color3(0f, 1f, 0f);
        GL.Vertex3(0f, 0f, 0f);
        GL.Vertex3(-g.X, -g.Y, -g.Z);
        GL.End();
        GL.PopMatrix();
        GL.Enable(EnableCap.Lighting);
    }
}
