using GameFramework;
using GameFramework.Imaging;
using Math_Implementation;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.15 Terrains: a grey-scale picture read as heights. One vertex per pixel, <see cref="Spacing"/> apart
/// on X and Z, centred on the origin; the pixel's grey (0..255) times <see cref="MaxHeight"/> / 255 is the
/// vertex's Y — white is high, black is low (the book has it the other way round: see the errata). Column
/// <c>i</c> of the picture runs along +X, row <c>j</c> (top row first) along +Z. Normals come from central
/// differences of the heights, so the grid can be lit per vertex.
/// </summary>
public sealed class HeightMap
{
    public const float Spacing = 0.5f;
    public const float MaxHeight = 8f;

    readonly float[,] heights;
    readonly Vector3[,] normals;

    public int Columns { get; }
    public int Rows { get; }

    public HeightMap(string path)
    {
        RgbaImage image = Png.Read(TextureManager.ResolvePath(path));
        Columns = image.Width;
        Rows = image.Height;
        heights = new float[Columns, Rows];
        for (int j = 0; j < Rows; j++)
            for (int i = 0; i < Columns; i++)
                heights[i, j] = image[i, j].R / 255f * MaxHeight; // white (255) = MaxHeight
        normals = new Vector3[Columns, Rows];
        for (int j = 0; j < Rows; j++)
            for (int i = 0; i < Columns; i++)
            {
                // The slope along X and Z from the neighbours (one-sided at the edges); the normal of the
                // surface y = h(x, z) is (-dh/dx, 1, -dh/dz).
                float dx = (Height(Math.Min(i + 1, Columns - 1), j) - Height(Math.Max(i - 1, 0), j))
                    / ((Math.Min(i + 1, Columns - 1) - Math.Max(i - 1, 0)) * Spacing);
                float dz = (Height(i, Math.Min(j + 1, Rows - 1)) - Height(i, Math.Max(j - 1, 0)))
                    / ((Math.Min(j + 1, Rows - 1) - Math.Max(j - 1, 0)) * Spacing);
                normals[i, j] = Vector3.Normalize(new Vector3(-dx, 1f, -dz));
            }
    }

    public float Height(int i, int j) => heights[i, j];
    public Vector3 Normal(int i, int j) => normals[i, j];

    /// <summary>The world position of vertex (i, j).</summary>
    public Vector3 Position(int i, int j) =>
        new((i - (Columns - 1) / 2f) * Spacing, heights[i, j], (j - (Rows - 1) / 2f) * Spacing);
}
