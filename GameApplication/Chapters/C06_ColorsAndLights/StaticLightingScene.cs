using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>1.6.5 The first version of the test scene: the same objects seen by a fixed camera at (0, 5, 10).</summary>
public sealed class StaticLightingScene : LightingScene
{
    public override void Update(float dTime) { }

    public override void Render()
    {
        Vector3 eyePos = new(0, 5, 10);
        Matrix4 lookAt = Matrix4.LookAt(eyePos, new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);
        grid.Render();
        RenderTorus();
        RenderSphere();
        RenderCube();
    }
}
