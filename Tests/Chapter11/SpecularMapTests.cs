using GameApplication.Chapters.C11_AdvancedTopics;
using GameHosting;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using Tests.Support;
using static Tests.Chapter11.SurfacesProbe;

namespace Tests.Chapter11;

/// <summary>1.11.5 Specular Mapping: the specular pass is scaled by the map texel by texel.</summary>
[TestOf(typeof(SpecularMap))]
public sealed class SpecularMapTests
{
    const int W = 400, H = 300;

    [Test]
    public void The_specular_pass_is_the_plain_highlight_times_the_specular_map()
    {
        int frame = 60;
        var diffuse = Render(() => new SpecularMap(specular: false), frame, W, H);
        var plain = TestRender.Frame(() => new SpecularMap(map: false), frame, W, H);
        var mapped = TestRender.Frame(() => new SpecularMap(map: true), frame, W, H);
        var map = Asset("tiles_specular.png");
        var projection = SpecularMap.Projection(W, H);
        int highlight = 0, bad = 0, wet = 0, dry = 0;
        string first = "";
        for (int y = 1; y < H; y += 2)
            for (int x = 1; x < W; x += 2)
            {
                if (diffuse.DepthAt(x, y) >= 1f) continue;
                int baseG = diffuse.Color[x, y].G, plainAdd = plain[x, y].G - baseG, mappedAdd = mapped[x, y].G - baseG;
                if (plainAdd < 40 || plain[x, y].G >= 250) continue; // in the highlight, not saturated
                var p = diffuse.WorldAt(x, y, projection, SpecularMap.View);
                float s = Bilinear(map, (p.X + SpecularMap.FloorHalf) / (2 * SpecularMap.FloorHalf), (p.Z + SpecularMap.FloorHalf) / (2 * SpecularMap.FloorHalf), 1);
                highlight++;
                if (s > 0.8f) wet++;
                if (s < 0.1f) dry++;
                if (MathF.Abs(mappedAdd - plainAdd * s) > 6 + 0.05f * plainAdd)
                {
                    bad++;
                    if (first == "") first = $"({x},{y}): map {s:F2}, plain adds {plainAdd}, mapped adds {mappedAdd}";
                }
            }
        Assert.That(wet, Is.GreaterThan(30), "the highlight crosses a puddle");
        Assert.That(dry, Is.GreaterThan(30), "and dry tiles");
        Assert.That(bad, Is.LessThan(highlight / 20), $"{bad} of {highlight} highlight pixels are not plain specular × map; first {first}");
    }
}
