using Math_Implementation;
using OpenTK.Input;

namespace GameFramework;

/// <summary>
/// The free-look camera of book section 1.10.5 ("Implementing a camera"): WASD moves it along its own
/// axes at <see cref="MoveSpeed"/> units a second, dragging with the left mouse button turns it
/// (yaw about world Y, pitch about its own X, clamped to ±90°). Alongside the view matrix it keeps
/// the plane through the camera facing forward (1.10.5.1, halfspace culling) and the six planes of
/// its view frustum (1.10.5.2).
/// </summary>
/// <remarks>
/// Fixes to the book's <c>Move3DCamera</c>: the camera's world matrix is <c>position * orientation</c>
/// (the halfspace page's <c>orientation * position</c> orbits the origin), the orientation is
/// <c>yaw * pitch</c> (the book's <c>pitch * yaw</c> pitches about the world X axis, which rolls the
/// view once the camera has turned), a pitch below −90° is clamped to −90° (the book sets +90°), and
/// the camera plane faces forward with <c>d = −n·p</c>, consistent with <see cref="Plane.HalfSpace"/>, and
/// its three points are the camera's local axes moved to world space once (the book rotates them twice).
/// </remarks>
public class Camera
{
    /// <summary>Turn about the world Y axis, in degrees; 0 looks down −Z.</summary>
    public float Yaw = 0f;
    /// <summary>Turn about the camera's X axis, in degrees; positive looks up.</summary>
    public float Pitch = 0f;
    public Vector3 CameraPosition = new Vector3(0, 0, 10);
    public Vector2 LastMousePosition = new Vector2();

    /// <summary>Degrees per pixel of mouse movement. The book's 0.01 turns one degree per 100 pixels.</summary>
    public float MouseSensitivity = 0.2f;

    /// <summary>Vertical field of view, near and far of the projection the frustum is extracted from.</summary>
    public float FieldOfView = 60.0f, Near = 0.01f, Far = 1000.0f;
    /// <summary>Width / height of the viewport; set it from <c>Resize</c>.</summary>
    public float Aspect = 1.0f;

    /// <summary>Camera to world (its axes in the columns, its position in column 3) and its inverse.</summary>
    public Matrix4 World { get; private set; } = Matrix4.Translate(new Vector3(0, 0, 10));
    public Matrix4 View { get; private set; } = Matrix4.Translate(new Vector3(0, 0, -10));
    /// <summary>The plane through the camera spanned by its X and Y axes, normal pointing where it looks.</summary>
    public Plane CameraPlane { get; private set; } = new Plane(new Vector3(0, 0, -1), 10);
    /// <summary>The view frustum in world space: left, right, bottom, top, near, far, normals inward.</summary>
    public Frustum Frustum { get; private set; } = new Frustum(Matrix4.Identity);

    public Matrix4 Projection => Matrix4.Perspective(FieldOfView, Aspect, Near, Far);

    /// <summary>Takes the mouse where it is now as the start of the first drag, and computes the first view.</summary>
    public Matrix4 Initialize(InputManager input)
    {
        LastMousePosition = new Vector2(input.MouseX, input.MouseY);
        return Move3DCamera(input, 0f);
    }

    /// <summary>Applies one update of input and returns the new view matrix.</summary>
    public Matrix4 Move3DCamera(InputManager input, float timeStep, float moveSpeed = 10f)
    {
        Vector2 mousePosition = new Vector2(input.MouseX, input.MouseY);
        Vector2 mouseMove = mousePosition - LastMousePosition;
        LastMousePosition = mousePosition;

        // Only while the button is held since an earlier update: the update that presses it only takes
        // the anchor, so a press after the mouse moved elsewhere does not jump the view.
        if (input.MouseDown(MouseButton.Left) && !input.MousePressed(MouseButton.Left))
        {
            Yaw -= MouseSensitivity * mouseMove.X;
            Pitch -= MouseSensitivity * mouseMove.Y;
            if (Pitch < -90f) Pitch = -90f;
            else if (Pitch > 90f) Pitch = 90f;
        }

        Matrix4 pitch = Matrix4.XRotation(Pitch);
        Matrix4 yaw = Matrix4.YRotation(Yaw);
        // Column vectors: pitch about the camera's own X axis first, then yaw about world Y.
        Matrix4 orientation = yaw * pitch;

        Vector3 right = Matrix4.MultiplyVector(orientation, new Vector3(1, 0, 0));
        // The camera's local +Z, which points backwards: the camera looks down −Z.
        Vector3 forward = Matrix4.MultiplyVector(orientation, new Vector3(0, 0, 1));

        if (input.KeyDown(Key.W)) CameraPosition += forward * -1f * moveSpeed * timeStep;
        if (input.KeyDown(Key.S)) CameraPosition += forward * moveSpeed * timeStep;
        if (input.KeyDown(Key.A)) CameraPosition += right * -1f * moveSpeed * timeStep;
        if (input.KeyDown(Key.D)) CameraPosition += right * moveSpeed * timeStep;

        Matrix4 position = Matrix4.Translate(CameraPosition);
        Matrix4 cameraWorldPosition = position * orientation;
        Matrix4 cameraViewMatrix = Matrix4.Inverse(cameraWorldPosition);

        // Halfspace: three points of the camera's XY plane, one unit right, left and up of it, moved
        // to world space. (The book takes the world matrix's columns, which are these axes already in
        // world space, and transforms them again: that rotates them twice and only works unturned.)
        // Right, left, up in that order give the normal Cross(left - right, up - right) = -(X x Y) = -Z:
        // forward.
        Vector3 planeRight = Matrix4.MultiplyPoint(cameraWorldPosition, new Vector3(1, 0, 0));
        Vector3 planeLeft = Matrix4.MultiplyPoint(cameraWorldPosition, new Vector3(-1, 0, 0));
        Vector3 planeUp = Matrix4.MultiplyPoint(cameraWorldPosition, new Vector3(0, 1, 0));
        CameraPlane = Plane.ComputePlane(planeRight, planeLeft, planeUp);

        // Frustum: the planes of projection * view (Gribb–Hartmann), in world space.
        Frustum = new Frustum(Projection * cameraViewMatrix);

        World = cameraWorldPosition;
        View = cameraViewMatrix;
        return cameraViewMatrix;
    }

    /// <summary>Sets the viewport's width / height and re-extracts the frustum for the current view.</summary>
    public void SetAspect(float aspect)
    {
        Aspect = aspect;
        Frustum = new Frustum(Projection * View);
    }

    /// <summary>The book's point test against the camera plane: on or in front of the camera.</summary>
    public bool InFrontOfCamera(Vector3 point) => Plane.HalfSpace(CameraPlane, point) >= 0;

    /// <summary>The book's <c>PointInFrustum</c>: false as soon as the point is behind one of the six planes.</summary>
    public bool PointInFrustum(Vector3 point) => Frustum.PointInFrustum(Frustum.Planes, point);
}
