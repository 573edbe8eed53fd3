using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>The 1.11 textures keep what the scenes rely on.</summary>
public sealed class SurfacesAssetTests
{
    [Test]
    public void The_normal_map_is_unit_normals_facing_out_of_the_surface()
    {
        var map = Asset("bricks_normal.png");
        int steep = 0;
        for (int y = 0; y < map.Height; y += 3)
            for (int x = 0; x < map.Width; x += 3)
            {
                var (r, g, b, _) = map[x, y];
                float nx = r / 127.5f - 1, ny = g / 127.5f - 1, nz = b / 127.5f - 1;
                Assert.That(MathF.Sqrt(nx * nx + ny * ny + nz * nz), Is.EqualTo(1f).Within(0.03f), $"texel ({x},{y}) is a unit vector");
                Assert.That(nz, Is.GreaterThan(0f), $"texel ({x},{y}) faces out");
                if (nz < 0.9f) steep++;
            }
        Assert.That(steep, Is.GreaterThan(500), "the bevels tilt the normals");
        Assert.That(map[0, 0], Is.EqualTo(((byte)128, (byte)128, (byte)255, (byte)255)), "mortar is flat");
    }

    [Test]
    public void The_ao_map_is_dark_beside_and_under_the_boxes_and_white_in_the_open()
    {
        var ao = Asset("ao_floor.png");
        int Texel(float world) => (int)((world + 4f) / 8f * ao.Width);
        // Box 0 spans x -3..-1, z -2.5..-0.5: under its middle, at its foot, and in the far open corner.
        Assert.That(ao[Texel(-2f), Texel(-1.5f)].R, Is.LessThan(60), "under the box");
        Assert.That(ao[Texel(-0.9f), Texel(-1.5f)].R, Is.LessThan(170), "at the foot of its wall");
        Assert.That(ao[Texel(3.8f), Texel(3.8f)].R, Is.GreaterThan(240), "in the open");
    }
}
