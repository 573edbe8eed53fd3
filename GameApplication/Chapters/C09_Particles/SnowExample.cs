using GameApplication.Chapters.C08_TextureMapping;
using GameFramework;
using Math_Implementation;

namespace GameApplication.Chapters.C09_Particles;

/// <summary>
/// 1.9.2.3 Snow Example: the textured-planes scene with its UI (1.8.12), and a snowstorm of up to 5000
/// flakes in the 10x10x10 box from the origin, drawn after the world and before the UI. It takes about
/// six seconds for the snow to reach the ground and fill the box.
/// </summary>
public class SnowExample : TexturedPlanesUI
{
    SnowstormParticleSystem snow = null!;

    public SnowstormParticleSystem Snow => snow;

    public override void Initialize()
    {
        base.Initialize();
        TextureManager.Instance.Initialize(); // the particle system loads its flake through the manager
        snow = new SnowstormParticleSystem(5000, new Vector3(0f, 0f, 0f), new Vector3(10f, 10f, 10f));
    }

    public override void Update(float dTime)
    {
        snow.Update(dTime);
    }

    protected override void RenderWorld()
    {
        base.RenderWorld();
        snow.Render(); // after the world, before the UI
    }

    public override void Shutdown()
    {
        snow.Shutdown();
        TextureManager.Instance.Shutdown();
        base.Shutdown();
    }
}
