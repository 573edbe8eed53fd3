using GameApplication.Chapters.C10_Optimization;
using GameFramework;
using Math_Implementation;

namespace Tests.Chapter10;

/// <summary>1.10.5: cameras placed by hand and the green head pixels the culling scenes' fixtures count.</summary>
public static class CullingProbe
{
    /// <summary>A 4:3 camera at <paramref name="position"/> turned by <paramref name="yaw"/>, its planes built.</summary>
    public static Camera At(Vector3 position, float yaw = 0)
    {
        var camera = new Camera { CameraPosition = position, Yaw = yaw, Aspect = 4f / 3f };
        camera.Move3DCamera(new InputManager(), 0f);
        return camera;
    }

    public static bool IsHeadGreen((byte R, byte G, byte B, byte A) p) => p.G > 40 && p.R < 40 && p.B < 40;

    /// <summary>Green head pixels in the main view, outside the map in the corner.</summary>
    public static int GreenInView(GameFramework.Imaging.RgbaImage image)
    {
        var (mx, my, mw, mh) = CullingMap.Viewport(image.Width, image.Height);
        int top = image.Height - (my + mh), count = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
                if (!(x >= mx && x < mx + mw && y >= top && y < top + mh) && IsHeadGreen(image[x, y])) count++;
        return count;
    }
}
