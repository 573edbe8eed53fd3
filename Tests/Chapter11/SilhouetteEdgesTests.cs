using GameApplication.Chapters.C11_AdvancedTopics;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter11;

/// <summary>1.11.7 Outlines, silhouette edges: the edges the edge list finds are black where the eye sees them.</summary>
[TestOf(typeof(SilhouetteEdges))]
public sealed class SilhouetteEdgesTests
{
    [TestCase(0)]
    [TestCase(90)]
    public void SilhouetteEdgesFromTheEdgeListAreBlackWhereSeen(int frame)
    {
        float seconds = frame * SceneDriver.FixedTimestep;
        var mesh = new EdgeMesh(ObjLoader.Load(Path.Combine(AppContext.BaseDirectory, AssetPaths.TestObject)).Positions);
        var model = Outlines.Model(seconds);
        var world = new EdgeMesh(ObjLoader.Load(Path.Combine(AppContext.BaseDirectory, AssetPaths.TestObject)).Positions, model);
        var projection = Matrix4.Perspective(60, TestRender.Width / (float)TestRender.Height, 0.1f, 100);
        var image = TestRender.Frame("outline-silhouette", frame);
        // The outer contour only: edges within 3 pixels of the sky in the head drawn without lines (the eyes'
        // and nose's inner silhouettes are partly hidden by the bumps around them).
        var plain = TestRender.Frame(() => new Outlines(OutlineMethod.None), frame);
        int seen = 0, black = 0;
        // The silhouette from the eye, worked out here: the two triangles of an edge disagree on facing the eye.
        Vector3 eye = Matrix4.MultiplyPoint(Matrix4.Inverse(model), Outlines.Eye);
        bool Faces(int t) => Vector3.Dot(mesh.FaceNormals[t], eye - mesh.Vertices[mesh.Triangles[t * 3]]) > 0;
        var silhouette = mesh.Edges.Where(e => Faces(e.Left) != Faces(e.Right)).Select(e => (mesh.Vertices[e.A], mesh.Vertices[e.B])).ToList();
        Assert.That(SilhouetteEdges.Silhouette(mesh, seconds), Has.Count.EqualTo(silhouette.Count), "the scene finds the same edges");
        foreach (var (a, b) in silhouette)
        {
            Vector3 mid = Matrix4.MultiplyPoint(model, (a + b) / 2);
            Vector3 d = mid - Outlines.Eye;
            bool hidden = false;
            for (int t = 0; t < world.TriangleCount && !hidden; t++)
                hidden = ShadowsGeometry.RayTriangle(Outlines.Eye, d, world.Vertices[world.Triangles[t * 3]], world.Vertices[world.Triangles[t * 3 + 1]], world.Vertices[world.Triangles[t * 3 + 2]]) is > 0 and < 0.98f;
            if (hidden) continue;
            Vector3 ndc = Matrix4.MultiplyPoint(projection * Outlines.View, mid);
            var (x, y) = TestRender.NdcToPixel(ndc.X, ndc.Y);
            if (!Pixels.AnyNear(plain, x, y, 3, Pixels.CadetBlue, 0)) continue;
            seen++;
            if (OutlinesTests.Black(image, x, y)) black++;
        }
        Assert.That(seen, Is.GreaterThan(25), "visible silhouette edges on the outer contour");
        Assert.That(black, Is.GreaterThan(seen * 9 / 10), $"{black} of {seen} visible silhouette edge midpoints are black");
    }
}
