using GameFramework;
using OpenTK.Input;
using GameHosting;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>Section 1.11, part 1: the surface techniques (terrain, multitexture, sub-textures, billboards,
/// normal, specular and ambient-occlusion maps, fire and rain particles).</summary>
public static class SurfaceScenes
{
    public static IEnumerable<SceneInfo> All =>
    [
        new("terrain-multitexture", "1.11.1", "Multi-Texturing", "Grass and dirt mixed by a mask on four texture units", () => new TerrainMultitexture(), [0, 60, 150],
            "The terrain with GL_COMBINE stages: the mask's alpha, grass, dirt INTERPOLATEd by the mask, then MODULATE by the lighting; frame 60 is grass only (key 1), 150 the mix again (key 3) after dirt only (key 2).",
            Keys: "1: grass only, 2: dirt only, 3: grass and dirt mixed by the mask",
            Script: new InputScript().Hold(Key.Number1, 30, 31).Hold(Key.Number2, 90, 91).Hold(Key.Number3, 120, 121),
            MustDiffer:
            [
                new(0, "terrain", 0, "the mask mixes dirt into the single-texture grass terrain", MinFraction: 0.15),
                new(60, "terrain-multitexture", 0, "grass only (key 1) loses the dirt path", MinFraction: 0.3),
            ]),
        new("sub-textures", "1.11.2", "Sub Textures", "PixelStore sub-rectangles and TexSubImage2D", () => new SubTextures(), [0, 40],
            "Left the whole taxi picture (cab outlined red, live corner green); middle the cab uploaded as its own texture with UnpackRowLength/SkipPixels/SkipRows; right a copy whose corner is rewritten each frame with TexSubImage2D (a radar sweep, frame 40 turned 60 degrees on).",
            MustDiffer: [new(40, "sub-textures", 0, "the TexSubImage2D region changes between frames", MinFraction: 0.005)]),
        new("billboards", "1.11.3", "Billboarding", "Cylindrical, spherical and fixed quads as the camera orbits", () => new Billboards(), [0, 150, 300],
            "Left trees are cylindrical billboards (forward = -camera forward, up kept, right = up x forward) and turn to the orbiting camera; right the same quads fixed facing +Z go thin from the side; the glows above are spherical billboards.",
            MustDiffer: [new(150, "billboards", 0, "the camera has orbited 50 degrees", MinFraction: 0.15)]),
        new("normal-mapping", "1.11.4", "Normal Mapping", "DOT3 bump mapping beside vertex lighting", () => new NormalMapping(), [0, 90],
            "Left: a normal map per texel and the light direction in the primary colour, combined with GL_COMBINE + GL_DOT3_RGB into N.L per pixel, plus an ambient of 0.3 on unit 1 (GL_ADD of a constant), times the brick colours on unit 2, so the bevels facing away from the light are dim brick, not black; right: the same bricks lit per vertex with the same ambient, flat. The light circles: frame 90 is 60 degrees on.",
            MustDiffer: [new(90, "normal-mapping", 0, "the bumps follow the light as it circles", MinFraction: 0.15)]),
        new("specular-map", "1.11.5", "Specular Mapping", "A specular map in a second, additive pass", () => new SpecularMap(), [0, 60, 150],
            "Pass 1 the tiles lit with ambient and diffuse; pass 2 the specular term only, times the specular map, added with BlendFunc(One, One): the circling lamp's highlight shines on the puddles only (frames 0, 60); key S drops the map and the whole floor shines (frame 150).",
            Keys: "S: specular map off / on",
            Script: new InputScript().Hold(Key.S, 100, 101),
            MustDiffer: [new(150, "specular-map", 60, "without the map the dry tiles shine too", MinFraction: 0.2)]),
        new("ambient-occlusion", "1.11.6", "Ambient Occlusion", "A baked AO map on a second texture unit", () => new AmbientOcclusion(), [0, 60],
            "Boxes on a tiled floor; unit 1 modulates the lit floor by the AO map baked by the asset generator (about 800 directions turned per texel: smooth, no bands), so the corners by the boxes darken (frame 0); key O turns the map off (frame 60).",
            Keys: "O: ambient occlusion off / on",
            Script: new InputScript().Hold(Key.O, 30, 31),
            MustDiffer: [new(60, "ambient-occlusion", 0, "without the AO map the contact shadows are gone", MinFraction: 0.15)]),
        new("fire-and-rain", "1.11.13", "Particles", "Additive fire, point-sprite embers and rain streaks", () => new FireAndRain(), [20, 120],
            "A camp fire of billboarded quads blended with BlendFunc(One, One), so flames add up and fade to black as they die; embers as point sprites (CoordReplace); rain as line streaks. Frame 20 the fire catching, frame 120 burning.",
            MustDiffer: [new(120, "fire-and-rain", 20, "the fire has grown and the rain has reached the ground", MinFraction: 0.03)]),
        new("terrain", "1.11.15", "Terrains", "A lit terrain from a height map", () => new Terrain(), [0, 240],
            "A 64x64 grid whose heights come from Assets/heightmap.png (white = high), lit per vertex with normals from the heights, one tiled grass texture; the camera flies round it."),
    ];
}
