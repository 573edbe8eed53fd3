namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.11 Solar System: the numbers the book leaves open, shared by <see cref="SolarSystem"/> (GL matrices)
/// and <see cref="SolarSystemCustom"/> (our matrices) so the two look identical.
/// The camera and projection are Mr.Roboto's: eye (10, 5, 15), 60° perspective, near 0.01, far 1000.
/// </summary>
public static class SolarSystemLayout
{
    /// <summary>A body circling its parent in the parent's X-Z plane, counter-clockwise seen from above.</summary>
    public sealed record Orbit(float Radius, float DegreesPerSecond, float StartDegrees, float Size, float R, float G, float B)
    {
        public float AngleAt(float seconds) => (StartDegrees + DegreesPerSecond * seconds) % 360.0f;
    }

    /// <summary>The stationary sun: a unit sphere (3 subdivisions, 1280 triangles), yellow, at (0, 2, 0).</summary>
    public const float SunX = 0.0f, SunY = 2.0f, SunZ = 0.0f, SunSize = 1.0f;
    public const int SunDivisions = 3, PlanetDivisions = 1;

    /// <summary>Two planets, each with one moon: (planet, its moon).</summary>
    public static readonly (Orbit Planet, Orbit Moon)[] Planets =
    [
        (new Orbit(Radius: 3.5f, DegreesPerSecond: 40.0f, StartDegrees: 0.0f, Size: 0.4f, 0.0f, 1.0f, 0.0f),      // green
         new Orbit(Radius: 0.9f, DegreesPerSecond: 150.0f, StartDegrees: 0.0f, Size: 0.15f, 0.0f, 1.0f, 1.0f)),    // cyan moon
        (new Orbit(Radius: 6.0f, DegreesPerSecond: 20.0f, StartDegrees: 135.0f, Size: 0.6f, 0.0f, 0.0f, 1.0f),    // blue
         new Orbit(Radius: 1.3f, DegreesPerSecond: 90.0f, StartDegrees: 45.0f, Size: 0.2f, 1.0f, 0.0f, 1.0f)),     // magenta moon
    ];
}
