using System.Globalization;
using System.Text;

namespace Math_Implementation;

/// <summary>
/// A 4x4 matrix in the book's conventions (1.5.10):
/// <list type="bullet">
/// <item>column vectors, v' = M·v, so A·B applies B first ("multiply right to left");</item>
/// <item><see cref="Matrix"/> is stored <b>row by row</b>: element [row, col] is <c>Matrix[row * 4 + col]</c>,
/// the basis vectors are columns 0–2 and the translation is column 3 (indices 3, 7, 11);</item>
/// <item>OpenGL wants the same matrix <b>column by column</b>: hand <see cref="OpenGL"/>
/// (= <c>Transpose(m).Matrix</c>) to <c>GL.LoadMatrix</c> / <c>GL.MultMatrix</c>;</item>
/// <item>right-handed, angles in degrees, counter-clockwise about the axis (as <c>GL.Rotate</c>).</item>
/// </list>
/// A class, as in the book: assignment shares the instance; every operation here returns a new matrix.
/// </summary>
public sealed class Matrix4
{
    /// <summary>The 16 elements, row-major: [row, col] = Matrix[row * 4 + col].</summary>
    public readonly float[] Matrix;

    /// <summary>The identity matrix (the book's stack starts from <c>new Matrix4()</c>).</summary>
    public Matrix4()
    {
        Matrix = new float[16];
        Matrix[0] = Matrix[5] = Matrix[10] = Matrix[15] = 1f;
    }

    /// <summary>Sixteen elements in row-major (reading) order, as in the book's LookAt <c>rot</c>.</summary>
    public Matrix4(float m00, float m01, float m02, float m03,
                   float m10, float m11, float m12, float m13,
                   float m20, float m21, float m22, float m23,
                   float m30, float m31, float m32, float m33)
    {
        Matrix = [m00, m01, m02, m03, m10, m11, m12, m13, m20, m21, m22, m23, m30, m31, m32, m33];
    }

    /// <summary>A copy of 16 row-major elements.</summary>
    public Matrix4(float[] rowMajor)
    {
        ArgumentNullException.ThrowIfNull(rowMajor);
        if (rowMajor.Length != 16)
            throw new ArgumentException($"a Matrix4 needs 16 elements, got {rowMajor.Length}", nameof(rowMajor));
        Matrix = (float[])rowMajor.Clone();
    }

    /// <summary>Takes ownership of an array built here (no copy).</summary>
    Matrix4(float[] owned, bool _) => Matrix = owned;

    /// <summary>A deep copy (the matrix stack's Push needs one: a Matrix4 is a class holding an array).</summary>
    public Matrix4(Matrix4 other) : this(other?.Matrix ?? throw new ArgumentNullException(nameof(other))) { }

    /// <summary>A new identity matrix.</summary>
    public static Matrix4 Identity => new();

    /// <summary>Element at <paramref name="row"/>, <paramref name="col"/> (0-based).</summary>
    public float this[int row, int col]
    {
        get => Matrix[Index(row, col)];
        set => Matrix[Index(row, col)] = value;
    }

    static int Index(int row, int col)
    {
        if ((uint)row > 3) throw new ArgumentOutOfRangeException(nameof(row), row, "a Matrix4 row is 0..3");
        if ((uint)col > 3) throw new ArgumentOutOfRangeException(nameof(col), col, "a Matrix4 column is 0..3");
        return row * 4 + col;
    }

    /// <summary>
    /// The matrix in OpenGL's memory order (column by column, translation at 12–14), ready for
    /// <c>GL.LoadMatrix</c> / <c>GL.MultMatrix</c>. A fresh array: the book's getter is <c>Transpose(this).Matrix</c>
    /// (it declares it <c>float</c>; it must be <c>float[]</c>).
    /// </summary>
    public float[] OpenGL => Transpose(this).Matrix;

    /// <summary>The inverse of <see cref="OpenGL"/>: a matrix from 16 column-major floats (for example from
    /// <c>GL.GetFloat(GetPName.ModelviewMatrix, …)</c>).</summary>
    public static Matrix4 FromOpenGL(float[] columnMajor)
    {
        ArgumentNullException.ThrowIfNull(columnMajor);
        if (columnMajor.Length != 16)
            throw new ArgumentException($"an OpenGL matrix has 16 elements, got {columnMajor.Length}", nameof(columnMajor));
        return Transpose(new Matrix4(columnMajor));
    }

    // ---- products ------------------------------------------------------------------------------------

    /// <summary>The row-by-column product A·B (B is applied to a vector first). Accumulates in double.</summary>
    public static Matrix4 Multiply(Matrix4 a, Matrix4 b)
    {
        ArgumentNullException.ThrowIfNull(a);
        ArgumentNullException.ThrowIfNull(b);
        var r = new float[16];
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
            {
                double sum = 0;
                for (int k = 0; k < 4; k++) sum += (double)a.Matrix[i * 4 + k] * b.Matrix[k * 4 + j];
                r[i * 4 + j] = (float)sum;
            }
        return new Matrix4(r, true);
    }

    public static Matrix4 operator *(Matrix4 a, Matrix4 b) => Multiply(a, b);

    /// <summary>M·v for a homogeneous column vector.</summary>
    public static Vector4 Transform(Matrix4 m, Vector4 v)
    {
        ArgumentNullException.ThrowIfNull(m);
        var a = m.Matrix;
        return new Vector4(
            (float)((double)a[0] * v.X + (double)a[1] * v.Y + (double)a[2] * v.Z + (double)a[3] * v.W),
            (float)((double)a[4] * v.X + (double)a[5] * v.Y + (double)a[6] * v.Z + (double)a[7] * v.W),
            (float)((double)a[8] * v.X + (double)a[9] * v.Y + (double)a[10] * v.Z + (double)a[11] * v.W),
            (float)((double)a[12] * v.X + (double)a[13] * v.Y + (double)a[14] * v.Z + (double)a[15] * v.W));
    }

    public static Vector4 operator *(Matrix4 m, Vector4 v) => Transform(m, v);

    /// <summary>
    /// Transforms a point (w = 1), then divides by the resulting w. For affine matrices w stays 1; for a
    /// projection·view matrix this gives normalised device coordinates.
    /// </summary>
    public static Vector3 MultiplyPoint(Matrix4 m, Vector3 point)
    {
        Vector4 r = Transform(m, new Vector4(point, 1f));
        return r.W == 1f ? r.Xyz : r.Xyz / r.W;
    }

    /// <summary>A point transformed as by <see cref="MultiplyPoint"/>; the book writes
    /// <c>Matrix4.Inverse(View) * new Vector3(0, 0, 0)</c> for the camera position.</summary>
    public static Vector3 operator *(Matrix4 m, Vector3 point) => MultiplyPoint(m, point);

    /// <summary>Transforms a direction (w = 0): the upper 3x3 only, translation ignored.</summary>
    public static Vector3 MultiplyVector(Matrix4 m, Vector3 direction) =>
        Transform(m, new Vector4(direction, 0f)).Xyz;

    // ---- transpose, determinant, inverse ---------------------------------------------------------------

    /// <summary>Rows become columns. Turns our row-major storage into OpenGL's column-major one.</summary>
    public static Matrix4 Transpose(Matrix4 m)
    {
        ArgumentNullException.ThrowIfNull(m);
        var a = m.Matrix;
        return new Matrix4(a[0], a[4], a[8], a[12],
                           a[1], a[5], a[9], a[13],
                           a[2], a[6], a[10], a[14],
                           a[3], a[7], a[11], a[15]);
    }

    public static float Determinant(Matrix4 m)
    {
        ArgumentNullException.ThrowIfNull(m);
        Cofactors(m, out _, out double det);
        return (float)det;
    }

    /// <summary>
    /// The general inverse (adjugate / determinant, in double). Throws for a singular matrix, for example a
    /// scale with a zero factor. For a camera world matrix (rotation·translation only) the transpose trick of
    /// <see cref="LookAt"/> is cheaper.
    /// </summary>
    public static Matrix4 Inverse(Matrix4 m)
    {
        ArgumentNullException.ThrowIfNull(m);
        Cofactors(m, out double[] adj, out double det);
        if (det == 0.0 || !double.IsFinite(det))
            throw new ArgumentException($"the matrix is singular (determinant {det}) and has no inverse:\n{m}", nameof(m));
        var r = new float[16];
        for (int i = 0; i < 16; i++) r[i] = (float)(adj[i] / det);
        return new Matrix4(r, true);
    }

    /// <summary>The adjugate (transposed cofactor matrix, row-major) and the determinant, via 2x2 minors.</summary>
    static void Cofactors(Matrix4 m, out double[] adj, out double det)
    {
        var a = m.Matrix;
        double a00 = a[0], a01 = a[1], a02 = a[2], a03 = a[3];
        double a10 = a[4], a11 = a[5], a12 = a[6], a13 = a[7];
        double a20 = a[8], a21 = a[9], a22 = a[10], a23 = a[11];
        double a30 = a[12], a31 = a[13], a32 = a[14], a33 = a[15];

        // 2x2 minors of the top two rows (s) and the bottom two rows (c).
        double s0 = a00 * a11 - a10 * a01, s1 = a00 * a12 - a10 * a02, s2 = a00 * a13 - a10 * a03;
        double s3 = a01 * a12 - a11 * a02, s4 = a01 * a13 - a11 * a03, s5 = a02 * a13 - a12 * a03;
        double c5 = a22 * a33 - a32 * a23, c4 = a21 * a33 - a31 * a23, c3 = a21 * a32 - a31 * a22;
        double c2 = a20 * a33 - a30 * a23, c1 = a20 * a32 - a30 * a22, c0 = a20 * a31 - a30 * a21;

        det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
        adj =
        [
            a11 * c5 - a12 * c4 + a13 * c3, -a01 * c5 + a02 * c4 - a03 * c3, a31 * s5 - a32 * s4 + a33 * s3, -a21 * s5 + a22 * s4 - a23 * s3,
            -a10 * c5 + a12 * c2 - a13 * c1, a00 * c5 - a02 * c2 + a03 * c1, -a30 * s5 + a32 * s2 - a33 * s1, a20 * s5 - a22 * s2 + a23 * s1,
            a10 * c4 - a11 * c2 + a13 * c0, -a00 * c4 + a01 * c2 - a03 * c0, a30 * s4 - a31 * s2 + a33 * s0, -a20 * s4 + a21 * s2 - a23 * s0,
            -a10 * c3 + a11 * c1 - a12 * c0, a00 * c3 - a01 * c1 + a02 * c0, -a30 * s3 + a31 * s1 - a32 * s0, a20 * s3 - a21 * s1 + a22 * s0,
        ];
    }

    // ---- model transforms --------------------------------------------------------------------------

    /// <summary>Translation by <paramref name="t"/>: column 3 = (t, 1). Same as <c>GL.Translate</c>.</summary>
    public static Matrix4 Translate(Vector3 t) => Translate(t.X, t.Y, t.Z);

    public static Matrix4 Translate(float x, float y, float z) =>
        new(1f, 0f, 0f, x,
            0f, 1f, 0f, y,
            0f, 0f, 1f, z,
            0f, 0f, 0f, 1f);

    /// <summary>Scale along the axes (negative mirrors). Same as <c>GL.Scale</c>.</summary>
    public static Matrix4 Scale(Vector3 s) => Scale(s.X, s.Y, s.Z);

    public static Matrix4 Scale(float x, float y, float z) =>
        new(x, 0f, 0f, 0f,
            0f, y, 0f, 0f,
            0f, 0f, z, 0f,
            0f, 0f, 0f, 1f);

    /// <summary>Uniform scale.</summary>
    public static Matrix4 Scale(float s) => Scale(s, s, s);

    /// <summary>Counter-clockwise rotation about +X, in degrees (Pitch in the camera chapter).</summary>
    public static Matrix4 XRotation(float degrees)
    {
        SinCos(degrees, out float s, out float c);
        return new Matrix4(1f, 0f, 0f, 0f,
                           0f, c, -s, 0f,
                           0f, s, c, 0f,
                           0f, 0f, 0f, 1f);
    }

    /// <summary>Counter-clockwise rotation about +Y, in degrees (Yaw in the camera chapter).</summary>
    public static Matrix4 YRotation(float degrees)
    {
        SinCos(degrees, out float s, out float c);
        return new Matrix4(c, 0f, s, 0f,
                           0f, 1f, 0f, 0f,
                           -s, 0f, c, 0f,
                           0f, 0f, 0f, 1f);
    }

    /// <summary>Counter-clockwise rotation about +Z, in degrees (Roll).</summary>
    public static Matrix4 ZRotation(float degrees)
    {
        SinCos(degrees, out float s, out float c);
        return new Matrix4(c, -s, 0f, 0f,
                           s, c, 0f, 0f,
                           0f, 0f, 1f, 0f,
                           0f, 0f, 0f, 1f);
    }

    /// <summary>
    /// Counter-clockwise rotation by <paramref name="degrees"/> about the axis (x, y, z), which is normalised
    /// here (the book says it "must be normalized"; like <c>GL.Rotate</c> we do it for the caller). The same
    /// matrix as <c>GL.Rotate(degrees, x, y, z)</c>.
    /// </summary>
    public static Matrix4 AngleAxis(float degrees, float x, float y, float z)
    {
        double length = Math.Sqrt((double)x * x + (double)y * y + (double)z * z);
        if (!(length > 0.0) || !double.IsFinite(length))
            throw new ArgumentException(
                string.Create(CultureInfo.InvariantCulture, $"the rotation axis ({x}, {y}, {z}) has no direction"));
        double ux = x / length, uy = y / length, uz = z / length;
        double rad = degrees * (Math.PI / 180.0);
        double c = Math.Cos(rad), s = Math.Sin(rad), t = 1.0 - c;
        return new Matrix4(
            (float)(t * ux * ux + c), (float)(t * ux * uy - s * uz), (float)(t * ux * uz + s * uy), 0f,
            (float)(t * ux * uy + s * uz), (float)(t * uy * uy + c), (float)(t * uy * uz - s * ux), 0f,
            (float)(t * ux * uz - s * uy), (float)(t * uy * uz + s * ux), (float)(t * uz * uz + c), 0f,
            0f, 0f, 0f, 1f);
    }

    public static Matrix4 AngleAxis(float degrees, Vector3 axis) => AngleAxis(degrees, axis.X, axis.Y, axis.Z);

    static void SinCos(float degrees, out float s, out float c)
    {
        double rad = degrees * (Math.PI / 180.0);
        s = (float)Math.Sin(rad);
        c = (float)Math.Cos(rad);
    }

    // ---- projections and view -----------------------------------------------------------------------

    /// <summary>
    /// The orthographic box [left, right] × [bottom, top] × [−near, −far] onto the NDC cube; the same matrix as
    /// <c>GL.Ortho</c>. near/far are signed distances along −Z and may be negative.
    /// </summary>
    public static Matrix4 Ortho(float left, float right, float bottom, float top, float near, float far)
    {
        RequireDifferent(left, right, nameof(left), nameof(right));
        RequireDifferent(bottom, top, nameof(bottom), nameof(top));
        RequireDifferent(near, far, nameof(near), nameof(far));
        double rl = (double)right - left, tb = (double)top - bottom, fn = (double)far - near;
        return new Matrix4(
            (float)(2.0 / rl), 0f, 0f, (float)(-(right + (double)left) / rl),
            0f, (float)(2.0 / tb), 0f, (float)(-(top + (double)bottom) / tb),
            0f, 0f, (float)(-2.0 / fn), (float)(-(far + (double)near) / fn),
            0f, 0f, 0f, 1f);
    }

    /// <summary>
    /// The perspective frustum whose near rectangle is [left, right] × [bottom, top] at z = −near, onto the
    /// NDC cube; the same matrix as <c>GL.Frustum</c> (the book's typo <c>Frusum</c>). One of the few matrices
    /// with [3,3] = 0 (and [3,2] = −1: w_clip = −z_eye).
    /// </summary>
    public static Matrix4 Frustum(float left, float right, float bottom, float top, float near, float far)
    {
        RequireDifferent(left, right, nameof(left), nameof(right));
        RequireDifferent(bottom, top, nameof(bottom), nameof(top));
        if (!(near > 0f)) throw new ArgumentOutOfRangeException(nameof(near), near, "the near plane distance must be > 0");
        if (!(far > near)) throw new ArgumentOutOfRangeException(nameof(far), far, $"the far plane distance must be > near ({near})");
        double rl = (double)right - left, tb = (double)top - bottom, fn = (double)far - near;
        return new Matrix4(
            (float)(2.0 * near / rl), 0f, (float)((right + (double)left) / rl), 0f,
            0f, (float)(2.0 * near / tb), (float)((top + (double)bottom) / tb), 0f,
            0f, 0f, (float)(-(far + (double)near) / fn), (float)(-2.0 * far * near / fn),
            0f, 0f, -1f, 0f);
    }

    /// <summary>
    /// Symmetric perspective: <paramref name="fov"/> is the full <b>vertical</b> field of view in degrees and
    /// <paramref name="aspect"/> is width / height. Returns
    /// <c>Frustum(-xMax, xMax, -yMax, yMax, near, far)</c> with yMax = near·tan(fov/2), xMax = yMax·aspect.
    /// </summary>
    public static Matrix4 Perspective(float fov, float aspect, float near, float far)
    {
        if (!(fov > 0f && fov < 180f)) throw new ArgumentOutOfRangeException(nameof(fov), fov, "the field of view must be between 0 and 180 degrees");
        if (!(aspect > 0f) || float.IsInfinity(aspect)) throw new ArgumentOutOfRangeException(nameof(aspect), aspect, "the aspect ratio (width / height) must be > 0");
        if (!(near > 0f)) throw new ArgumentOutOfRangeException(nameof(near), near, "the near plane distance must be > 0");
        float yMax = (float)(near * Math.Tan(fov * Math.PI / 360.0));
        float xMax = yMax * aspect;
        return Frustum(-xMax, xMax, -yMax, yMax, near, far);
    }

    /// <summary>
    /// The view matrix of a camera at <paramref name="position"/> looking at <paramref name="target"/>
    /// (gluLookAt): rows right, up, −forward, then the translation by −position. Sends the eye to the origin
    /// and the target onto −Z.
    /// <para>Book fixes: the up vector is not re-normalised with the gist's <c>s[0]*u[0]</c> term (it is unit
    /// already), and the "faster" form is <c>Transpose(rot) * Translate(-position)</c>, not
    /// <c>trans * Transpose(rot)</c>.</para>
    /// </summary>
    public static Matrix4 LookAt(Vector3 position, Vector3 target, Vector3 worldUp)
    {
        Vector3 toTarget = target - position;
        if (!(toTarget.LengthSquared > 0f))
            throw new ArgumentException($"LookAt: the camera position {position} and the target {target} coincide");
        Vector3 cameraForward = Vector3.Normalize(toTarget);
        Vector3 side = Vector3.Cross(cameraForward, worldUp);
        // |forward × up| = |up|·sin(angle): below 1e-6 (0.00006°) there is no usable right axis.
        if (!(side.Length > 1e-6f * worldUp.Length))
            throw new ArgumentException($"LookAt: the up vector {worldUp} is zero or parallel to the view direction {cameraForward}");
        Vector3 cameraRight = Vector3.Normalize(side);
        Vector3 cameraUp = Vector3.Cross(cameraRight, cameraForward); // unit: right ⟂ forward, both unit

        // The camera's rotation has columns right, up, -forward; its inverse is its transpose.
        var rotT = new Matrix4(
            cameraRight.X, cameraRight.Y, cameraRight.Z, 0f,
            cameraUp.X, cameraUp.Y, cameraUp.Z, 0f,
            -cameraForward.X, -cameraForward.Y, -cameraForward.Z, 0f,
            0f, 0f, 0f, 1f);
        return rotT * Translate(position * -1f);
    }

    static void RequireDifferent(float a, float b, string nameA, string nameB)
    {
        if (a == b || !float.IsFinite(a) || !float.IsFinite(b))
            throw new ArgumentException(
                string.Create(CultureInfo.InvariantCulture, $"{nameA} ({a}) and {nameB} ({b}) must be finite and different"));
    }

    public override string ToString()
    {
        var sb = new StringBuilder();
        for (int i = 0; i < 4; i++)
        {
            sb.Append(i == 0 ? "[" : " ");
            for (int j = 0; j < 4; j++)
                sb.Append(string.Create(CultureInfo.InvariantCulture, $"{Matrix[i * 4 + j],12:0.######}"));
            sb.Append(i == 3 ? "]" : "\n");
        }
        return sb.ToString();
    }
}
