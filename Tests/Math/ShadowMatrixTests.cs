using Math_Implementation;

namespace Tests.MathTests;

/// <summary>The planar shadow matrix M = (P·L)·I − L ⊗ P (1.11.8) for point and directional lights.</summary>
public class ShadowMatrixTests
{
    static readonly Plane Floor = new(new Vector3(0, 1, 0), 0);

    [Test]
    public void APointLightsShadowOnTheFloorIsTheClassicFormula()
    {
        var light = new Vector4(1, 5, 2, 1);
        var x = new Vector3(0.5f, 1.5f, -0.3f);
        Vector3 s = ShadowMatrix.ShadowOf(Floor, light, x);
        // Similar triangles: the ray from the light through x reaches y = 0 after ly / (ly - y) of the way.
        float t = light.Y / (light.Y - x.Y);
        MathAssert.Vector(new Vector3(light.X + t * (x.X - light.X), 0, light.Z + t * (x.Z - light.Z)), s, 1e-5f, "shadow point");
    }

    [Test]
    public void TheMatrixIsDotTimesIdentityMinusTheOuterProduct()
    {
        var p = new Vector4(0, 1, 0, 0);
        var l = new Vector4(2, 4, 1, 1);
        MathAssert.Rows(new float[,]
        {
            { 4, -2, 0, 0 },
            { 0, 0, 0, 0 },
            { 0, -1, 4, 0 },
            { 0, -1, 0, 4 },
        }, ShadowMatrix.Project(p, l), 1e-6f, "P·L = 4; row i is 4·e_i − L[i]·P");
    }

    [Test]
    public void ShadowsLieOnThePlaneAndOnTheLightRay()
    {
        var random = new Random(118);
        for (int i = 0; i < 300; i++)
        {
            var normal = Vector3.Normalize(random.NextVector(1f) + new Vector3(0, 2, 0));
            var plane = new Plane(normal, (float)random.NextDouble() * 2 - 1);
            bool directional = i % 2 == 1;
            Vector3 lightPoint = random.NextVector(3f) + normal * 8f;
            var light = directional ? new Vector4(Vector3.Normalize(normal + random.NextVector(0.5f)), 0) : new Vector4(lightPoint, 1);
            // A point between the light and the plane.
            Vector3 x = random.NextVector(1f) + normal * 2f;
            Vector3 s = ShadowMatrix.ShadowOf(plane, light, x);
            Assert.That(Plane.HalfSpace(plane, s), Is.EqualTo(0f).Within(1e-3f), "on the plane");
            Vector3 ray = directional ? light.Xyz : lightPoint - x;
            Vector3 toShadow = s - x;
            Assert.That(Vector3.Cross(Vector3.Normalize(ray), toShadow).Length, Is.LessThan(1e-3f), "along the light's ray");
            Assert.That(Vector3.Dot(ray, toShadow), Is.LessThan(0f), "on the far side of the point from the light");
        }
    }

    [Test]
    public void PointsOnThePlaneAreTheirOwnShadow()
    {
        var light = new Vector4(0.3f, 1, 0.2f, 0);
        var onFloor = new Vector3(1.5f, 0, -2);
        MathAssert.Vector(onFloor, ShadowMatrix.ShadowOf(Floor, light, onFloor), 1e-6f, "on the plane");
    }

    [Test]
    public void ADirectionalLightShiftsEveryPointByTheSameSlope()
    {
        var light = new Vector4(1, 2, 0, 0); // 1 across for every 2 up
        MathAssert.Vector(new Vector3(-1, 0, 0), ShadowMatrix.ShadowOf(Floor, light, new Vector3(0, 2, 0)), 1e-6f, "from y = 2");
        MathAssert.Vector(new Vector3(1.5f, 0, 3), ShadowMatrix.ShadowOf(Floor, light, new Vector3(2, 1, 3)), 1e-6f, "from y = 1");
    }
}
