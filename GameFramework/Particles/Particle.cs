using Math_Implementation;

namespace GameFramework.Particles;

/// <summary>
/// Book 1.9.2.1: one particle, data only — the system it belongs to moves and draws it.
/// </summary>
public class Particle
{
    // These are used in our demo
    public Vector3 position = new Vector3();
    public Vector3 velocity = new Vector3();
    public float size = 0f;

    // Unused in our demo, might be nice for other systems
    public float[] color = new float[4];
}
