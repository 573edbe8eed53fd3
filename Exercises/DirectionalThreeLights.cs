using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>directional-three-lights</c> (book 1.6.5.1 Directional lights, On your own):
/// Add a third light (Light2) to the two-light scene: configure it to point straight left,
/// (1, 0, 0, 0), and be green. As the book does, this starts as a copy of the two-light scene.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check directional-three-lights</c> (see docs/exercises.md).
/// </summary>
[Exercise("directional-three-lights")]
public class DirectionalThreeLightsExercise : LightingScene
{
    public override void Initialize()
    {
        base.Initialize(); // the floor, depth test and culling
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

        // Your third light here.
    }
}
