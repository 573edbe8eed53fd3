using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// The set the shadow scenes of 1.11.8–1.11.10 share, so that their pictures can be held against each other:
/// a grey floor (y = 0, 6×6 units, ending well inside the view so a shadow can fall off its edge), the
/// project's head (1.10) floating above it and a short blue pillar under its shadow, one point light and the
/// camera. It only draws geometry; every shadow technique is in its own scene file.
/// </summary>
public sealed class ShadowStage
{
    public const float FloorHalfSize = 3.0f;
    public static readonly Plane FloorPlane = new(new Vector3(0, 1, 0), 0);
    public static readonly Vector3 HeadPosition = new(0, 1.5f, 0);
    public const float HeadTurn = 30.0f; // degrees about Y: the face looks towards the light
    public static readonly Vector3 PillarCentre = new(-1.5f, 0.5f, 0.9f);
    public static readonly Vector3 PillarHalfSize = new(0.3f, 0.5f, 0.3f);

    /// <summary>The light of the volume and shadow-map scenes: up and to the right, low enough to be in the high
    /// camera's view (its marker near the top of the frame), so the shadows are seen falling away from it — the
    /// head's to the left over the pillar. It lights the face from the side (not edge-on), so the ears and the
    /// snout shadow the head itself.</summary>
    public static readonly Vector3 FixedLight = new(2.2f, 3.6f, 0.0f);

    public static readonly Vector3 HighEye = new(0, 4.2f, 6.5f);
    public static readonly Vector3 HighTarget = new(0, 0.5f, 0);
    /// <summary>Down in the head's shadow, looking out over the lit floor (the z-fail case).</summary>
    public static readonly Vector3 LowEye = new(-1.1f, 0.45f, -0.3f);
    public static readonly Vector3 LowTarget = new(1.8f, 0.0f, 2.8f);

    public const float FieldOfView = 60.0f, Near = 0.1f, Far = 100.0f;

    public static Matrix4 HeadModel => Matrix4.Translate(HeadPosition) * Matrix4.YRotation(HeadTurn);
    public static Matrix4 PillarModel => Matrix4.Translate(PillarCentre) * Matrix4.Scale(PillarHalfSize);

    public static Matrix4 View(Vector3 eye, Vector3 target) => Matrix4.LookAt(eye, target, Vector3.UnitY);
    public static Matrix4 HighView => View(HighEye, HighTarget);

    /// <summary>The camera of the shadow-volume and shadow-map scenes at a time: high for 2 s, then down
    /// into the head's shadow over 2 s, then still.</summary>
    public static (Vector3 Eye, Vector3 Target) CameraAt(float seconds)
    {
        float s = Math.Clamp((seconds - 2.0f) / 2.0f, 0, 1);
        s = s * s * (3 - 2 * s);
        return (HighEye + (LowEye - HighEye) * s, HighTarget + (LowTarget - HighTarget) * s);
    }

    public ObjMesh HeadMesh { get; private set; } = null!;
    OBJModel head = null!;

    public void Initialize()
    {
        HeadMesh = ObjLoader.Load(Path.Combine(AppContext.BaseDirectory, AssetPaths.TestObject));
        head = new OBJModel(HeadMesh);
    }

    public void Shutdown() => head.Destroy();

    /// <summary>The head's and the pillar's triangles with their edges, in model space, with their model matrices
    /// (for shadow volumes, whose caps must be transformed exactly as the casters are drawn).</summary>
    public (EdgeMesh Mesh, Matrix4 Model)[] CasterEdges() =>
    [
        (new EdgeMesh(HeadMesh.Positions), HeadModel),
        (new EdgeMesh(Primitives.CubeTriangles().SelectMany(v => new[] { v.X, v.Y, v.Z }).ToArray()), PillarModel),
    ];

    /// <summary>Light 0 as a white point light at <paramref name="light"/>; call with the view matrix loaded.</summary>
    public static void PlaceLight(Vector3 light)
    {
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { light.X, light.Y, light.Z, 1.0f });
    }

    /// <summary>Colour material, a dim global ambient (what a shadow keeps) and a white diffuse light 0.</summary>
    public static void SetUpLighting()
    {
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Enable(EnableCap.ColorMaterial);
        GL.ColorMaterial(MaterialFace.Front, ColorMaterialParameter.AmbientAndDiffuse);
        GL.LightModel(LightModelParameter.LightModelAmbient, new float[] { 0.3f, 0.3f, 0.3f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { 0.0f, 0.0f, 0.0f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new float[] { 0.8f, 0.8f, 0.8f, 1.0f });
    }

    public void DrawFloor()
    {
        GL.Color3(0.85f, 0.85f, 0.8f);
        // Subdivided so the point light's per-vertex lighting shades it smoothly.
        Primitives.DrawPlane(FloorHalfSize, 0.0f, 4);
    }

    /// <summary>The head and the pillar, each under its model matrix, onto the current modelview; in their
    /// own colours, or in the current colour when <paramref name="ownColours"/> is false (a shadow pass).</summary>
    public void DrawCasters(bool ownColours = true)
    {
        GL.PushMatrix();
        GL.MultMatrix(HeadModel.OpenGL);
        if (ownColours) GL.Color3(0.95f, 0.6f, 0.3f);
        head.Render(true, false);
        GL.PopMatrix();

        GL.PushMatrix();
        GL.MultMatrix(PillarModel.OpenGL);
        if (ownColours) GL.Color3(0.35f, 0.5f, 0.95f);
        Primitives.Cube();
        GL.PopMatrix();
    }

    /// <summary>The colour of the light's marker.</summary>
    public static readonly (float R, float G, float B) MarkerColour = (1.0f, 0.95f, 0.3f);

    /// <summary>A small unlit yellow ball where the light is (it casts no shadow), so the picture shows where the
    /// shadows fall from.</summary>
    public static void DrawLightMarker(Vector3 light)
    {
        GL.Disable(EnableCap.Lighting);
        GL.PushMatrix();
        GL.Translate(light.X, light.Y, light.Z);
        GL.Scale(0.12f, 0.12f, 0.12f);
        GL.Color3(MarkerColour.R, MarkerColour.G, MarkerColour.B);
        Primitives.DrawSphere(1);
        GL.PopMatrix();
        GL.Enable(EnableCap.Lighting);
    }
}
