using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>How Mr.Roboto's limbs turn: not at all, about the limb's centre ("rotating at the elbow"), or about its top.</summary>
public enum RobotJoints { None, Centre, Pivot }

/// <summary>
/// Where Mr.Roboto is seen from: the book's camera at (10, 5, 15), or from his right side, where the swing about X
/// runs across the view (the pivot lesson's pictures).
/// </summary>
public enum RobotCamera { Book, Side }

/// <summary>
/// 1.5.9 Mr.Roboto: eight coloured cubes made into a robot with the matrix stack. The whole robot is one
/// Push/Translate; each part is a Push, Translate, Scale, DrawCube, Pop. The feet are pushed inside their
/// leg's Push, so they move with the leg (and live in its scaled space). The limbs swing ±20° at
/// 50°/s, left arm with right leg, right arm with left leg. With <see cref="RobotJoints.Pivot"/> each
/// limb turns about its top (shoulder, hip): translate its top to the origin, rotate, translate back.
/// Perspective 60°, near 0.01, far 1000; camera at (10, 5, 15) looking at the origin, as in the book. From there the
/// swing about X runs mostly towards the viewer, so the pivot lesson's pictures (the elbow exercise and its pivoted
/// twin) take <see cref="RobotCamera.Side"/>: from his right, where the limbs swing across the view. The variants of 1.5.10–1.5.12
/// (ortho, the reader's own matrices and LookAt) are this listing with its projection or view swapped, so they
/// derive from it and override <see cref="SetProjection"/> or <see cref="SetView"/> only.
/// As in the book's listing, the class carries its own copies of the chapter's helpers (LookAt, Perspective,
/// DrawCube): Mr.Roboto is the first scene the book writes out whole.
/// </summary>
public class MrRoboto(RobotJoints joints = RobotJoints.Pivot, RobotCamera camera = RobotCamera.Book) : Game
{
    protected Grid grid = null!;

    protected float leftArmRot = -15.0f, leftArmDir = 1.0f;
    protected float rightArmRot = 15.0f, rightArmDir = -1.0f;
    protected float leftLegRot = 15.0f, leftLegDir = -1.0f;
    protected float rightLegRot = -15.0f, rightLegDir = 1.0f;

    protected RobotJoints Joints => joints;

    public float LeftArmRot => leftArmRot;
    public float RightArmRot => rightArmRot;
    public float LeftLegRot => leftLegRot;
    public float RightLegRot => rightLegRot;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest); // THIS CALL IS NEEDED: the cubes overlap in depth
    }

    public override void Update(float dTime)
    {
        if (joints == RobotJoints.None) return;
        // Each limb turns 50 degrees a second; past ±20 it is clamped to ±20 and turns round.
        leftArmRot += 50.0f * dTime * leftArmDir;
        if (leftArmRot > 20.0f || leftArmRot < -20.0f)
        {
            leftArmRot = leftArmRot < 0.0f ? -20.0f : 20.0f;
            leftArmDir *= -1.0f;
        }
        rightArmRot += 50.0f * dTime * rightArmDir;
        if (rightArmRot > 20.0f || rightArmRot < -20.0f)
        {
            rightArmRot = rightArmRot < 0.0f ? -20.0f : 20.0f;
            rightArmDir *= -1.0f;
        }
        leftLegRot += 50.0f * dTime * leftLegDir;
        if (leftLegRot > 20.0f || leftLegRot < -20.0f)
        {
            leftLegRot = leftLegRot < 0.0f ? -20.0f : 20.0f;
            leftLegDir *= -1.0f;
        }
        rightLegRot += 50.0f * dTime * rightLegDir;
        if (rightLegRot > 20.0f || rightLegRot < -20.0f)
        {
            rightLegRot = rightLegRot < 0.0f ? -20.0f : 20.0f;
            rightLegDir *= -1.0f;
        }
    }

    public override void Render()
    {
        GL.Viewport(0, 0, Width, Height);
        SetProjection();
        SetView();
        grid.Render();
        DrawRobot(-1.0f, 1.0f, 0.0f);
    }

    protected virtual void SetProjection()
    {
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        Perspective(60.0f, (float)Width / (float)Height, 0.01f, 1000.0f);
    }

    protected virtual void SetView()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        if (camera == RobotCamera.Side) // not the book's: from his right, at his middle, so the limbs swing across the view
            LookAt(8.0f, 4.0f, 0.0f, 0.0f, 2.5f, 0.0f, 0.0f, 1.0f, 0.0f);
        else
            LookAt(10.0f, 5.0f, 15.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
    }

    /// <summary>The robot's eight cubes, written out part by part as the book writes them.</summary>
    void DrawRobot(float x, float y, float z)
    {
        GL.PushMatrix();
        GL.Translate(x, y, z);

        // Head
        GL.Color3(1.0f, 0.0f, 0.0f);
        GL.PushMatrix();
        GL.Translate(1.0f, 4.0f, 0.0f);
        GL.Scale(0.5f, 0.5f, 0.5f);
        DrawCube();
        GL.PopMatrix();

        // Body
        GL.Color3(0.0f, 1.0f, 0.0f);
        GL.PushMatrix();
        GL.Translate(1.0f, 2.5f, 0.0f);
        GL.Scale(0.75f, 1.0f, 0.5f);
        DrawCube();
        GL.PopMatrix();

        // Left arm
        GL.Color3(0.0f, 0.0f, 1.0f);
        GL.PushMatrix();
        GL.Translate(0.0f, 2.25f, 0.0f);
        if (joints == RobotJoints.Pivot) GL.Translate(0.0f, 1.0f, 0.0f);  // UnPivot: put the top back
        if (joints != RobotJoints.None) GL.Rotate(leftArmRot, 1.0f, 0.0f, 0.0f);
        if (joints == RobotJoints.Pivot) GL.Translate(0.0f, -1.0f, 0.0f); // Pivot: the limb's top (y = +1 of the cube) to the origin
        GL.Scale(0.25f, 1.0f, 0.25f);
        DrawCube();
        GL.PopMatrix();

        // Right arm
        GL.Color3(1.0f, 0.0f, 1.0f);
        GL.PushMatrix();
        GL.Translate(2.0f, 2.25f, 0.0f);
        if (joints == RobotJoints.Pivot) GL.Translate(0.0f, 1.0f, 0.0f);  // UnPivot: put the top back
        if (joints != RobotJoints.None) GL.Rotate(rightArmRot, 1.0f, 0.0f, 0.0f);
        if (joints == RobotJoints.Pivot) GL.Translate(0.0f, -1.0f, 0.0f); // Pivot: the limb's top (y = +1 of the cube) to the origin
        GL.Scale(0.25f, 1.0f, 0.25f);
        DrawCube();
        GL.PopMatrix();

        // Left leg
        GL.Color3(1.0f, 1.0f, 0.0f);
        GL.PushMatrix();
        GL.Translate(0.5f, 0.5f, 0.0f);
        if (joints == RobotJoints.Pivot) GL.Translate(0.0f, 1.0f, 0.0f);  // UnPivot: put the top back
        if (joints != RobotJoints.None) GL.Rotate(leftLegRot, 1.0f, 0.0f, 0.0f);
        if (joints == RobotJoints.Pivot) GL.Translate(0.0f, -1.0f, 0.0f); // Pivot: the limb's top (y = +1 of the cube) to the origin
        GL.Scale(0.25f, 1.0f, 0.25f);
        DrawCube();

        // Left foot: still inside the leg's Push, so it is relative to the (scaled) leg and swings with it.
        GL.PushMatrix();
        GL.Translate(0.0f, -1.0f, 1.0f);
        GL.Scale(1.0f, 0.25f, 2.0f);
        DrawCube();
        GL.PopMatrix();
        GL.PopMatrix();

        // Right leg, "baby blue"
        GL.Color3(0.0f, 1.0f, 1.0f);
        GL.PushMatrix();
        GL.Translate(1.5f, 0.5f, 0.0f);
        if (joints == RobotJoints.Pivot) GL.Translate(0.0f, 1.0f, 0.0f);  // UnPivot: put the top back
        if (joints != RobotJoints.None) GL.Rotate(rightLegRot, 1.0f, 0.0f, 0.0f);
        if (joints == RobotJoints.Pivot) GL.Translate(0.0f, -1.0f, 0.0f); // Pivot: the limb's top (y = +1 of the cube) to the origin
        GL.Scale(0.25f, 1.0f, 0.25f);
        DrawCube();

        // Right foot: still inside the leg's Push, so it is relative to the (scaled) leg and swings with it.
        GL.PushMatrix();
        GL.Translate(0.0f, -1.0f, 1.0f);
        GL.Scale(1.0f, 0.25f, 2.0f);
        DrawCube();
        GL.PopMatrix();
        GL.PopMatrix();
        GL.PopMatrix();
    }

    /// <summary>
    /// Multiplies the current matrix by a view matrix: camera at eye, looking at target, with up roughly
    /// up. Rows of the rotation are side, up and -forward; then the world is moved by -eye.
    /// The book's gist re-normalises up with <c>s[0]*u[0] + u[1]*u[1] + u[2]*u[2]</c>, which stretches
    /// the picture vertically; up is already unit length, so it is not re-normalised here (see errata).
    /// </summary>
    protected static void LookAt(float eyeX, float eyeY, float eyeZ, float targetX, float targetY, float targetZ,
        float upX, float upY, float upZ)
    {
        float len = (float)Math.Sqrt(upX * upX + upY * upY + upZ * upZ);
        upX /= len; upY /= len; upZ /= len;

        float[] f = [targetX - eyeX, targetY - eyeY, targetZ - eyeZ];
        len = (float)Math.Sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
        f[0] /= len; f[1] /= len; f[2] /= len;

        // side = forward x up
        float[] s = [f[1] * upZ - f[2] * upY, f[2] * upX - f[0] * upZ, f[0] * upY - f[1] * upX];
        len = (float)Math.Sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        s[0] /= len; s[1] /= len; s[2] /= len;

        // up = side x forward, unit length because side and forward are unit and perpendicular
        float[] u = [s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]];

        float[] result =
        [
            s[0], u[0], -f[0], 0.0f,
            s[1], u[1], -f[1], 0.0f,
            s[2], u[2], -f[2], 0.0f,
            0.0f, 0.0f, 0.0f, 1.0f,
        ];
        GL.MultMatrix(result);
        GL.Translate(-eyeX, -eyeY, -eyeZ);
    }

    /// <summary>
    /// Multiplies the current matrix by a symmetric perspective frustum: <paramref name="fov"/> is the full
    /// vertical field of view in degrees, <paramref name="aspectRatio"/> width / height.
    /// </summary>
    public static void Perspective(float fov, float aspectRatio, float znear, float zfar)
    {
        float ymax = znear * (float)Math.Tan(fov * Math.PI / 360.0f);
        float xmax = ymax * aspectRatio;
        GL.Frustum(-xmax, xmax, -ymax, ymax, znear, zfar);
    }

    /// <summary>A cube from -1 to 1 on every axis, as 12 triangles counter-clockwise seen from outside.</summary>
    public static void DrawCube()
    {
        GL.Begin(PrimitiveType.Triangles);
        foreach (var (x, y, z) in CubeVertices) GL.Vertex3(x, y, z);
        GL.End();
    }

    static readonly (float X, float Y, float Z)[] CubeVertices =
    [
        (-1, -1, -1), (-1, -1, 1), (-1, 1, 1),
        (1, 1, -1), (-1, -1, -1), (-1, 1, -1),
        (1, -1, 1), (-1, -1, -1), (1, -1, -1),
        (1, 1, -1), (1, -1, -1), (-1, -1, -1),
        (-1, -1, -1), (-1, 1, 1), (-1, 1, -1),
        (1, -1, 1), (-1, -1, 1), (-1, -1, -1),
        (-1, 1, 1), (-1, -1, 1), (1, -1, 1),
        (1, 1, 1), (1, -1, -1), (1, 1, -1),
        (1, -1, -1), (1, 1, 1), (1, -1, 1),
        (1, 1, 1), (1, 1, -1), (-1, 1, -1),
        (1, 1, 1), (-1, 1, -1), (-1, 1, 1),
        (1, 1, 1), (-1, 1, 1), (1, -1, 1),
    ];
}
