using Math_Implementation;

namespace Tests.Chapter08;

/// <summary>World point to pixel (top-left origin) with the book's standard projection, computed with Math_Implementation.</summary>
public static class Projector
{
    public static (float X, float Y) ToPixel(Vector3 world, Matrix4 view, int width = 400, int height = 300, Matrix4? model = null)
    {
        var projection = Matrix4.Perspective(60f, width / (float)height, 0.01f, 1000f);
        var clip = projection * view * (model ?? new Matrix4()) * new Vector4(world, 1f);
        float x = clip.X / clip.W, y = clip.Y / clip.W;
        return ((x + 1f) * 0.5f * width, (1f - y) * 0.5f * height);
    }

    public static (int X, int Y) ToPixelIndex(Vector3 world, Matrix4 view, int width = 400, int height = 300, Matrix4? model = null)
    {
        var (x, y) = ToPixel(world, view, width, height, model);
        return ((int)MathF.Floor(x), (int)MathF.Floor(y));
    }

    /// <summary>How many pixels a sphere of <paramref name="radius"/> at eye distance <paramref name="distance"/> spans (approximately), for 60° fov.</summary>
    public static float RadiusInPixels(float radius, float distance, int height = 300) =>
        radius / distance * (height / 2f) / MathF.Tan(30f * MathF.PI / 180f);
}
