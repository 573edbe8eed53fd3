using System.Diagnostics;
using System.Text;
using GameFramework;
using GameFramework.Imaging;

namespace Tests.Fuzz;

/// <summary>
/// Seeded mutation fuzzing of the two readers of untrusted files, the OBJ loader and the PNG loader: the files of
/// Corpus/ (written by this project) are mutated — bits flipped, bytes replaced by ones parsers trip on, ranges
/// deleted, repeated or spliced from another file, numbers swapped for extreme ones — and each result must be a
/// valid mesh or image, or an <see cref="InvalidDataException"/> of one clean line naming the file; any other
/// exception is a bug, reported with the seed and the mutation that found it.
/// </summary>
/// <remarks>
/// In the suite a few thousand mutations run under a time budget. The long run is one command:
/// <c>OPENGL1X_FUZZ_SECONDS=600 dotnet test --filter FullyQualifiedName~Tests.Fuzz</c> (OPENGL1X_FUZZ_SEED picks
/// another seed; a failure prints the seed and iteration, so it replays with the same command).
/// </remarks>
public class FuzzTests
{
    static readonly string CorpusFolder = Path.Combine(AppContext.BaseDirectory, "Fuzz", "Corpus");

    static int Seed => int.TryParse(Environment.GetEnvironmentVariable("OPENGL1X_FUZZ_SEED"), out int seed) ? seed : 20261215;

    /// <summary>The time budget: 8 s in the suite (or the environment's OPENGL1X_FUZZ_SECONDS), at most <see cref="SuiteIterations"/> then.</summary>
    static TimeSpan Budget => double.TryParse(Environment.GetEnvironmentVariable("OPENGL1X_FUZZ_SECONDS"), System.Globalization.CultureInfo.InvariantCulture, out double s)
        ? TimeSpan.FromSeconds(s) : TimeSpan.FromSeconds(8);

    static bool LongRun => Environment.GetEnvironmentVariable("OPENGL1X_FUZZ_SECONDS") != null;

    const int SuiteIterations = 3000;

    static readonly byte[][] Interesting =
    [
        [0], [0xFF], [(byte)'\n'], [(byte)'\r'], [(byte)'/'], [(byte)'-'], [(byte)'#'], [(byte)' '], [(byte)'f', (byte)' '],
        "1e39"u8.ToArray(), "-2147483649"u8.ToArray(), "NaN"u8.ToArray(), "0"u8.ToArray(), "//"u8.ToArray(), [0xEF, 0xBB, 0xBF], [0xC3, 0x28],
        [0x7F, 0xFF, 0xFF, 0xFF], [0x80, 0, 0, 0], [0, 0, 0, 0],
    ];

    static byte[] Mutate(byte[] input, byte[] other, Random random)
    {
        var bytes = new List<byte>(input);
        int steps = 1 + random.Next(4);
        for (int step = 0; step < steps; step++)
        {
            int at = bytes.Count == 0 ? 0 : random.Next(bytes.Count);
            switch (random.Next(7))
            {
                case 0 when bytes.Count > 0: bytes[at] ^= (byte)(1 << random.Next(8)); break;
                case 1 when bytes.Count > 0: bytes[at] = (byte)random.Next(256); break;
                case 2: bytes.InsertRange(at, Interesting[random.Next(Interesting.Length)]); break;
                case 3 when bytes.Count > 0: bytes.RemoveRange(at, Math.Min(bytes.Count - at, 1 + random.Next(16))); break;
                case 4 when bytes.Count > 0:
                    int length = Math.Min(bytes.Count - at, 1 + random.Next(64));
                    var range = bytes.GetRange(at, length);
                    for (int copies = random.Next(1, 4); copies > 0; copies--) bytes.InsertRange(at, range);
                    break;
                case 5 when other.Length > 0:
                    int from = random.Next(other.Length);
                    bytes.InsertRange(at, other.Skip(from).Take(1 + random.Next(64)));
                    break;
                case 6: bytes.RemoveRange(at, bytes.Count - at); break; // truncate
            }
        }
        return [.. bytes];
    }

    static void Fuzz(string pattern, Action<byte[]> read, Action<byte[]>? checkValid = null)
    {
        var corpus = Directory.GetFiles(CorpusFolder, pattern).Order(StringComparer.Ordinal).Select(File.ReadAllBytes).ToArray();
        Assert.That(corpus, Has.Length.GreaterThanOrEqualTo(3), $"corpus {pattern} in {CorpusFolder}");
        foreach (var file in corpus) read(file); // the corpus itself reads cleanly
        var random = new Random(Seed);
        var clock = Stopwatch.StartNew();
        int iterations = 0, rejected = 0;
        while (clock.Elapsed < Budget && (LongRun || iterations < SuiteIterations))
        {
            var input = Mutate(corpus[random.Next(corpus.Length)], corpus[random.Next(corpus.Length)], random);
            try { read(input); }
            catch (InvalidDataException e)
            {
                rejected++;
                Assert.That(e.Message, Does.StartWith("fuzz."), $"seed {Seed}, iteration {iterations}: the error names the file");
                Assert.That(e.Message.Any(char.IsControl), Is.False, $"seed {Seed}, iteration {iterations}: one printable line: {e.Message}");
            }
            catch (Exception e)
            {
                Assert.Fail($"seed {Seed}, iteration {iterations}: {e.GetType().Name}: {e.Message}{Environment.NewLine}input: {Convert.ToBase64String(input)}{Environment.NewLine}{e.StackTrace}");
            }
            iterations++;
        }
        TestContext.Out.WriteLine($"{pattern}: {iterations} mutations in {clock.Elapsed.TotalSeconds:0.0} s, {rejected} rejected with a clean error, {iterations - rejected} read");
        Assert.That(iterations, Is.GreaterThanOrEqualTo(100), "the budget allowed too few mutations to mean anything");
        Assert.That(rejected, Is.GreaterThan(0).And.LessThan(iterations), "the mutations reach both the errors and the valid results");
    }

    [Test]
    public void ObjLoaderGivesAMeshOrACleanError() => Fuzz("*.obj", bytes =>
    {
        using var reader = new StreamReader(new MemoryStream(bytes), Encoding.UTF8, detectEncodingFromByteOrderMarks: true);
        var mesh = ObjLoader.Parse(reader, "fuzz.obj");
        int corners = mesh.Positions.Length / 3;
        if (mesh.Positions.Length % 9 != 0 || (mesh.HasNormals && mesh.Normals.Length != corners * 3) || (mesh.HasTexCoords && mesh.TexCoords.Length != corners * 2)
            || !mesh.Positions.All(float.IsFinite) || !mesh.Normals.All(float.IsFinite) || !mesh.TexCoords.All(float.IsFinite))
            throw new InvalidOperationException($"an inconsistent mesh: {mesh.Positions.Length} position, {mesh.Normals.Length} normal, {mesh.TexCoords.Length} texture floats");
        // Warnings reach the user's terminal as they are: each one printable line naming the file, at most one of each kind.
        if (mesh.Warnings.Count > 3 || mesh.Warnings.Any(w => !w.StartsWith("fuzz.obj:", StringComparison.Ordinal) || w.Any(char.IsControl)))
            throw new InvalidOperationException($"a warning that is not one clean line naming the file: {string.Join(" | ", mesh.Warnings.Select(w => Convert.ToBase64String(Encoding.UTF8.GetBytes(w))))}");
    });

    [Test]
    public void PngLoaderGivesAnImageOrACleanError() => Fuzz("*.png", bytes =>
    {
        var image = Png.Decode(bytes, "fuzz.png");
        if (image.Width <= 0 || image.Height <= 0 || image.Pixels.Length != image.Width * image.Height * 4)
            throw new InvalidOperationException($"an inconsistent image {image.Width}x{image.Height} with {image.Pixels.Length} bytes");
    });
}
