using System.Text;
using GameFramework;

namespace Tests.ObjMeshes;

/// <summary>The OBJ reader of book section 1.10 without GL: what it accepts, how it flattens, how it fails.</summary>
public class ObjLoaderTests
{
    const string Square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

    static float[] Corner(float[] data, int corner, int size) => data.Skip(corner * size).Take(size).ToArray();

    [Test]
    public void Plain_vertex_indices_are_one_based()
    {
        var mesh = ObjLoader.Parse(Square + "f 1 2 3\n", "t.obj");
        Assert.That(mesh.TriangleCount, Is.EqualTo(1));
        Assert.That(mesh.Positions, Is.EqualTo(new float[] { 0, 0, 0, 1, 0, 0, 1, 1, 0 }));
        Assert.That(mesh.HasNormals, Is.False);
        Assert.That(mesh.HasTexCoords, Is.False);
    }

    [Test]
    public void All_four_face_forms_pick_the_right_attributes()
    {
        string attrs = "vt 0.25 0.75\nvt 0.5 0.5 0.9\nvn 0 0 1\nvn 0 1 0\n";
        var vVt = ObjLoader.Parse(Square + attrs + "f 1/2 2/1 3/2\n", "t.obj");
        Assert.That(vVt.TexCoords, Is.EqualTo(new[] { 0.5f, 0.5f, 0.25f, 0.75f, 0.5f, 0.5f }), "vt keeps u and v and drops w");
        Assert.That(vVt.HasNormals, Is.False);

        var full = ObjLoader.Parse(Square + attrs + "f 4/1/2 3/2/1 2/1/2\n", "t.obj");
        Assert.That(Corner(full.Positions, 0, 3), Is.EqualTo(new float[] { 0, 1, 0 }));
        Assert.That(Corner(full.Normals, 0, 3), Is.EqualTo(new float[] { 0, 1, 0 }));
        Assert.That(Corner(full.Normals, 1, 3), Is.EqualTo(new float[] { 0, 0, 1 }));
        Assert.That(Corner(full.TexCoords, 1, 2), Is.EqualTo(new[] { 0.5f, 0.5f }));

        // The book's example: f 1//2 4//5 6//8 takes 1,4,6 as positions and 2,5,8 as normals.
        var vVn = ObjLoader.Parse(Square + attrs + "f 1//2 3//1 4//2\n", "t.obj");
        Assert.That(vVn.HasTexCoords, Is.False);
        Assert.That(vVn.Normals, Is.EqualTo(new float[] { 0, 1, 0, 0, 0, 1, 0, 1, 0 }));
        Assert.That(Corner(vVn.Positions, 1, 3), Is.EqualTo(new float[] { 1, 1, 0 }));
    }

    [Test]
    public void Negative_indices_count_back_from_the_last_element_read()
    {
        var mesh = ObjLoader.Parse("v 9 9 9\n" + Square + "vn 1 0 0\nf -4//-1 -3//-1 -2//-1\nv 5 5 5\nf -1//-1 -2//-1 -3//-1\n", "t.obj");
        Assert.That(Corner(mesh.Positions, 0, 3), Is.EqualTo(new float[] { 0, 0, 0 }));
        Assert.That(Corner(mesh.Positions, 2, 3), Is.EqualTo(new float[] { 1, 1, 0 }));
        // After the sixth v, -1 is (5,5,5) and -3 is (1,1,0).
        Assert.That(Corner(mesh.Positions, 3, 3), Is.EqualTo(new float[] { 5, 5, 5 }));
        Assert.That(Corner(mesh.Positions, 5, 3), Is.EqualTo(new float[] { 1, 1, 0 }));
    }

    [Test]
    public void Polygons_become_triangle_fans_around_their_first_vertex()
    {
        var mesh = ObjLoader.Parse(Square + "v 0.5 1.5 0\nf 1 2 3 5 4\n", "t.obj");
        Assert.That(mesh.FaceCount, Is.EqualTo(1));
        Assert.That(mesh.TriangleCount, Is.EqualTo(3));
        var corners = Enumerable.Range(0, 9).Select(i => (Corner(mesh.Positions, i, 3)[0], Corner(mesh.Positions, i, 3)[1])).ToArray();
        Assert.That(corners, Is.EqualTo(new[] { (0f, 0f), (1f, 0f), (1f, 1f), (0f, 0f), (1f, 1f), (0.5f, 1.5f), (0f, 0f), (0.5f, 1.5f), (0f, 1f) }));
    }

    [Test]
    public void Comments_blank_lines_CRLF_BOM_tabs_and_leading_spaces_are_fine()
    {
        string text = "\uFEFF# a comment\r\n\r\n   \r\n\tv\t0  0 0 # trailing comment\r\n  v 1 0 0\r\nv 1e0 1.0E+0 -0.0\r\n\r\n\t f 1 2\t3\r\n";
        var bytes = Encoding.UTF8.GetPreamble().Concat(Encoding.UTF8.GetBytes(text.TrimStart('\uFEFF'))).ToArray();
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, "bom-crlf.obj");
        File.WriteAllBytes(path, bytes);
        var mesh = ObjLoader.Load(path);
        Assert.That(mesh.VertexCount, Is.EqualTo(3));
        Assert.That(mesh.TriangleCount, Is.EqualTo(1));
        Assert.That(Corner(mesh.Positions, 2, 3), Is.EqualTo(new float[] { 1, 1, 0 }));
        // The same text as a string with the mark still in it.
        Assert.That(ObjLoader.Parse(text, "t.obj").TriangleCount, Is.EqualTo(1));
    }

    [Test]
    public void Grouping_smoothing_material_and_display_statements_are_read_past_silently()
    {
        var mesh = ObjLoader.Parse("mtllib cube.mtl\no Cube\ng side\ns off\ns 1\nusemtl Material_ray.png\nmg 1 0.5\nlod 50\n" + Square + "f 1 2 3\n", "t.obj");
        Assert.That(mesh.TriangleCount, Is.EqualTo(1));
        Assert.That(mesh.Warnings, Is.Empty);
    }

    [Test]
    public void Unknown_statements_are_skipped_with_one_warning_naming_the_first()
    {
        var mesh = ObjLoader.Parse(Square + "vw 0.5 0.5\nf 1 2 3\nfoo_2 bar\nvw 1\nf 1 3 4\n", "t.obj");
        Assert.That(mesh.TriangleCount, Is.EqualTo(2), "the mesh around them is read whole");
        Assert.That(mesh.Warnings, Is.EqualTo(new[] { "t.obj:5: 'vw' is no statement this reader knows: skipped, and 2 more unknown statement line(s) after it" }));
        Assert.That(ObjLoader.Parse(Square + "f 1 2 3\nvw 1\n", "t.obj").Warnings, Is.EqualTo(new[] { "t.obj:6: 'vw' is no statement this reader knows: skipped" }));
    }

    [Test]
    public void Lines_points_curves_and_surfaces_are_read_past_with_a_warning_that_they_are_not_drawn()
    {
        var mesh = ObjLoader.Parse(Square + "vp 0.5\nf 1 2 3\nl 1 2\np 3\n", "t.obj");
        Assert.That(mesh.TriangleCount, Is.EqualTo(1));
        Assert.That(mesh.Warnings, Is.EqualTo(new[] { "t.obj:5: 'vp' is not drawn (only faces are), and 2 more line, point, curve or surface statement line(s) after it" }));
    }

    [Test]
    public void Faces_of_mixed_forms_are_read_filling_in_what_a_corner_lacks()
    {
        // Corner 1 has uv and normal, corner 2 a normal, corner 3 neither: the face is one triangle in the z = 0 plane,
        // wound counter-clockwise seen from +z, so its face normal is +z.
        var mesh = ObjLoader.Parse(Square + "vt 0.25 0.75\nvn 1 0 0\nvn 0 1 0\nf 1/1/1 2//2 3\n", "t.obj");
        Assert.That(mesh.TriangleCount, Is.EqualTo(1));
        Assert.That(mesh.Normals, Is.EqualTo(new float[] { 1, 0, 0, 0, 1, 0, 0, 0, 1 }), "given normals kept; the third corner takes the face normal");
        Assert.That(mesh.TexCoords, Is.EqualTo(new[] { 0.25f, 0.75f, 0, 0, 0, 0 }), "corners without a texture coordinate take (0, 0)");
        Assert.That(mesh.Warnings, Is.EqualTo(new[] { "t.obj:8: the face corner '2//2' is not of the form of the file's first (v/vt/vn): "
            + "1 corner(s) without a normal take their triangle's face normal, 2 corner(s) without a texture coordinate take (0, 0)" }));

        // Between faces: the first face gives normals, the second none; its face normal follows its winding (here -z).
        var faces = ObjLoader.Parse(Square + "vn 0 0 1\nf 1//1 2//1 3//1\nf 1 4 3\n", "t.obj");
        Assert.That(faces.Normals[9..], Is.EqualTo(new float[] { 0, 0, -1, 0, 0, -1, 0, 0, -1 }));
        Assert.That(faces.Warnings.Single(), Does.StartWith("t.obj:7: the face corner '1' is not of the form of the file's first (v//vn): 3 corner(s) without a normal"));
        Assert.That(faces.HasTexCoords, Is.False);
    }

    [Test]
    public void An_empty_file_and_a_file_of_blank_lines_end()
    {
        Assert.That(ObjLoader.Parse("", "t.obj").TriangleCount, Is.Zero);
        // The book's loop never read past the first short line.
        Assert.That(ObjLoader.Parse("\n\n\nv 0 0 0\n\nv 1 0 0\nv 0 1 0\n\nf 1 2 3\n\n", "t.obj").TriangleCount, Is.EqualTo(1));
    }

    static string ErrorOf(string text) =>
        Assert.Throws<InvalidDataException>(() => ObjLoader.Parse(text, "broken.obj"))!.Message;

    [TestCase("v 1 2\n", 1, "'v' needs 3 to 7 numbers")]
    [TestCase(Square + "f 1 2\n", 5, "a face needs at least 3 vertices")]
    [TestCase(Square + "f 1 2 5\n", 5, "vertex index 5 is out of range: 4 vertices defined so far")]
    [TestCase(Square + "f 1 2 -5\n", 5, "vertex index -5 is out of range")]
    [TestCase(Square + "f 0 1 2\n", 5, "vertex index 0")]
    [TestCase(Square + "f 1//1 2//1 3//1\n", 5, "normal index 1 is out of range: 0 normals defined so far")]
    [TestCase(Square + "vt 0 0\nf 1/2 2/1 3/1\n", 6, "texture coordinate index 2 is out of range")]
    [TestCase(Square + "f 1 2 x\n", 5, "'x' is not a vertex index")]
    [TestCase(Square + "f 1 2 /3\n", 5, "is not a face vertex")]
    [TestCase(Square + "vn 0 0 1\nf 1// 2//1 3//1\n", 6, "without a normal index")]
    [TestCase("v 1 0 zero\n", 1, "'zero' is not a number")]
    [TestCase("v 1,5 0 0\n", 1, "'1,5' is not a number")]
    [TestCase("v 1 0 NaN\n", 1, "'NaN' is not a number")]
    [TestCase("\n# c\n1.5 2 3\n", 3, "'1.5' is not an OBJ statement: a line starts with a keyword (v, vt, vn, f, o, g, ...) or '#'")]
    [TestCase("v 0 0 0\n\u00e9t\u00e9 1\n", 2, "is not an OBJ statement")]
    public void A_broken_line_is_one_error_with_file_and_line(string text, int line, string message)
    {
        string error = ErrorOf(text);
        Assert.That(error, Does.StartWith($"broken.obj:{line}: "));
        Assert.That(error, Does.Contain(message));
    }

    [Test]
    public void A_missing_file_is_file_not_found_naming_it()
    {
        var e = Assert.Throws<FileNotFoundException>(() => ObjLoader.Load("no/such/mesh.obj"))!;
        Assert.That(e.Message, Is.EqualTo("no/such/mesh.obj: no such OBJ file"));
    }

    [Test]
    public void A_binary_file_is_rejected_not_loaded_as_nothing()
    {
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, "not-an-obj.obj");
        File.WriteAllBytes(path, [0x89, (byte)'P', (byte)'N', (byte)'G', 13, 10, 26, 10, 0, 0, 0, 13]);
        var e = Assert.Throws<InvalidDataException>(() => ObjLoader.Load(path))!;
        Assert.That(e.Message, Does.Contain(":1: "));
    }

    /// <summary>The loader reads numbers through a fast path for plain decimals; every number must come out as the
    /// runtime's own parser reads it, bit for bit: seeded random values in the forms exporters write (6 to 9
    /// decimals, exponents, signs, leading zeros, integers) and the forms only the runtime takes.</summary>
    [Test]
    public void Numbers_read_exactly_as_the_runtime_parses_them()
    {
        var random = new Random(6);
        var words = new List<string> { "0", "-0", "+0", "-0.0", "1.", ".5", "+.5", "-.5", "16777216", "16777217", "0.1", "1e10", "1e-10", "1e11",
            "1E5", "2.5e+3", "7e-45", "3.4028235e38", "1e-46", "0.000000001", "123456789012", "00000.5000000", "-16777216e-10", "1.17549435e-38" };
        for (int i = 0; i < 3000; i++)
        {
            double magnitude = Math.Pow(10, random.Next(-12, 12)) * random.NextDouble();
            string format = (i % 6) switch { 0 => "F6", 1 => "F9", 2 => "E7", 3 => "R", 4 => "F0", _ => "G5" };
            string word = (random.Next(2) == 0 ? -magnitude : magnitude).ToString(format, System.Globalization.CultureInfo.InvariantCulture);
            words.Add(i % 7 == 0 ? word.Replace("E", "e", StringComparison.Ordinal) : word);
        }
        var text = new StringBuilder();
        foreach (var word in words) text.Append("v ").Append(word).Append(" 0 0\n");
        // One degenerate face per vertex, so that corner 3k is vertex k.
        var read = ObjLoader.Parse(text + string.Concat(Enumerable.Range(1, words.Count).Select(k => $"f {k} {k} {k}\n")), "numbers.obj");
        Assert.That(read.VertexCount, Is.EqualTo(words.Count));
        for (int k = 0; k < words.Count; k++)
        {
            float expected = float.Parse(words[k], System.Globalization.NumberStyles.Float, System.Globalization.CultureInfo.InvariantCulture);
            Assert.That(BitConverter.SingleToInt32Bits(read.Positions[k * 9]), Is.EqualTo(BitConverter.SingleToInt32Bits(expected)), words[k]);
        }
        Assert.Multiple(() =>
        {
            Assert.That(Assert.Throws<InvalidDataException>(() => ObjLoader.Parse("v 1e39 0 0\n", "t.obj"))!.Message, Does.Contain("'1e39' is not a number"));
            Assert.That(Assert.Throws<InvalidDataException>(() => ObjLoader.Parse("v 1e 0 0\n", "t.obj"))!.Message, Does.Contain("'1e' is not a number"));
            Assert.That(Assert.Throws<InvalidDataException>(() => ObjLoader.Parse("v - 0 0\n", "t.obj"))!.Message, Does.Contain("'-' is not a number"));
            Assert.That(Assert.Throws<InvalidDataException>(() => ObjLoader.Parse(Square + "f 1 2 99999999999\n", "t.obj"))!.Message, Does.Contain("'99999999999' is not a vertex index"));
            Assert.That(ObjLoader.Parse(Square + "f +1 2 -1\n", "t.obj").Positions[6..9], Is.EqualTo(new float[] { 0, 1, 0 }));
        });
    }

    /// <summary>Loading allocates about the flattened arrays and the indexed ones, not a string per line and word:
    /// at most twice the file's size for a 200,000-triangle sphere with v/vt/vn faces (about 20 MB of text; it was
    /// fifteen times the file before).</summary>
    [Test]
    public void Loading_allocates_at_most_twice_the_file()
    {
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"sphere-{Environment.ProcessId}.obj");
        const int rings = 200, segments = 500;
        using (var writer = new StreamWriter(path))
        {
            var invariant = System.Globalization.CultureInfo.InvariantCulture;
            for (int r = 0; r <= rings; r++)
                for (int s = 0; s <= segments; s++)
                {
                    double theta = Math.PI * r / rings, phi = 2 * Math.PI * s / segments;
                    writer.Write(string.Create(invariant, $"v {Math.Sin(theta) * Math.Cos(phi):F6} {Math.Cos(theta):F6} {Math.Sin(theta) * Math.Sin(phi):F6}\n"));
                    writer.Write(string.Create(invariant, $"vt {s / (double)segments:F6} {r / (double)rings:F6}\n"));
                    writer.Write(string.Create(invariant, $"vn {Math.Sin(theta) * Math.Cos(phi):F6} {Math.Cos(theta):F6} {Math.Sin(theta) * Math.Sin(phi):F6}\n"));
                }
            for (int r = 0; r < rings; r++)
                for (int s = 0; s < segments; s++)
                {
                    int a = r * (segments + 1) + s + 1, b = a + segments + 1;
                    writer.Write(string.Create(invariant, $"f {a}/{a}/{a} {b}/{b}/{b} {a + 1}/{a + 1}/{a + 1}\nf {a + 1}/{a + 1}/{a + 1} {b}/{b}/{b} {b + 1}/{b + 1}/{b + 1}\n"));
                }
        }
        try
        {
            long size = new FileInfo(path).Length;
            ObjLoader.Load(path); // once for the JIT and the runtime's own first allocations
            long before = GC.GetAllocatedBytesForCurrentThread();
            var mesh = ObjLoader.Load(path);
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            Assert.That(mesh.TriangleCount, Is.EqualTo(2 * rings * segments));
            Assert.That(allocated, Is.LessThan(2 * size), $"{allocated:N0} bytes allocated for a file of {size:N0} bytes");
        }
        finally
        {
            File.Delete(path);
        }
    }
}

