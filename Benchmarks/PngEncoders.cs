using System.Diagnostics;
using System.Globalization;
using GameFramework.Imaging;
using GameHosting.Imaging;
using SixLabors.ImageSharp;
using SixLabors.ImageSharp.Formats.Png;
using SixLabors.ImageSharp.PixelFormats;
using SkiaSharp;
using StbImageWriteSharp;

namespace Benchmarks;

/// <summary>
/// <c>dotnet run -c Release --project Benchmarks -- png [GOLDEN-FOLDER] [ROUNDS]</c>: every PNG encoder in the
/// running over all goldens (default Tests/Goldens), in interleaved rounds (encoder A B C … over all images, then
/// again), single-threaded. Prints each encoder's median time over the rounds, its ratio to StbImageWriteSharp
/// within each round (median), the bytes written, and whether every file decodes to the golden's RGBA.
/// </summary>
public static class PngEncoders
{
    sealed record Encoder(string Name, Func<RgbaImage, byte[]> Encode);

    static Encoder[] Encoders =>
    [
        new("StbImageWriteSharp 1.16.7", image =>
        {
            using var stream = new MemoryStream();
            new ImageWriter().WritePng(image.Pixels, image.Width, image.Height, StbImageWriteSharp.ColorComponents.RedGreenBlueAlpha, stream);
            return stream.ToArray();
        }),
        new("SkiaSharp 3.119.1, zlib 6, all filters", image => Skia(image, 6)),
        new("SkiaSharp 3.119.1, zlib 1, all filters", image => Skia(image, 1)),
        new("ImageSharp 2.1.13, level 6, RGB", image => ImageSharp(image, PngCompressionLevel.DefaultCompression)),
        new("ImageSharp 2.1.13, level 1, RGB", image => ImageSharp(image, PngCompressionLevel.BestSpeed)),
        new("PngWriter, ZLibStream 6, adaptive (goldens)", image => PngWriter.Encode(image, 6, PngWriter.Filter.Adaptive)),
        new("PngWriter, ZLibStream 6, Paeth", image => PngWriter.Encode(image, 6, PngWriter.Filter.Paeth)),
        new("PngWriter, ZLibStream 1, adaptive (renders)", image => PngWriter.Encode(image, 1, PngWriter.Filter.Adaptive)),
        new("PngWriter, ZLibStream 1, Paeth", image => PngWriter.Encode(image, 1, PngWriter.Filter.Paeth)),
        new("PngWriter, ZLibStream 1, Up", image => PngWriter.Encode(image, 1, PngWriter.Filter.Up)),
        new("PngWriter, ZLibStream 1, none", image => PngWriter.Encode(image, 1, PngWriter.Filter.None)),
        new("PngWriter, ZLibStream 6, adaptive, RGBA", image => PngWriter.Encode(image, 6, PngWriter.Filter.Adaptive, rgb: false)),
    ];

    static byte[] Skia(RgbaImage image, int level)
    {
        var info = new SKImageInfo(image.Width, image.Height, SKColorType.Rgba8888, SKAlphaType.Unpremul);
        var pinned = System.Runtime.InteropServices.GCHandle.Alloc(image.Pixels, System.Runtime.InteropServices.GCHandleType.Pinned);
        try
        {
            using var pixmap = new SKPixmap(info, pinned.AddrOfPinnedObject(), image.Width * 4);
            using var data = pixmap.Encode(new SKPngEncoderOptions(SKPngEncoderFilterFlags.AllFilters, level));
            return (data ?? throw new InvalidOperationException("SkiaSharp could not encode")).ToArray();
        }
        finally
        {
            pinned.Free();
        }
    }

    static byte[] ImageSharp(RgbaImage image, PngCompressionLevel level)
    {
        using var picture = SixLabors.ImageSharp.Image.LoadPixelData<Rgba32>(image.Pixels, image.Width, image.Height);
        using var stream = new MemoryStream();
        picture.SaveAsPng(stream, new PngEncoder { CompressionLevel = level, ColorType = PngColorType.Rgb, BitDepth = PngBitDepth.Bit8 });
        return stream.ToArray();
    }

    public static int Run(string[] args)
    {
        string folder = args.Length > 0 ? args[0] : Path.Combine("Tests", "Goldens");
        int rounds = args.Length > 1 ? int.Parse(args[1], CultureInfo.InvariantCulture) : 5;
        var files = Directory.GetFiles(folder, "*.png", SearchOption.AllDirectories).Order(StringComparer.Ordinal).ToArray();
        var images = files.Select(Png.Read).ToArray();
        long goldenBytes = files.Sum(f => new FileInfo(f).Length);
        Console.WriteLine($"{images.Length} goldens from {folder} ({goldenBytes / 1e6:F1} MB as stored), {rounds} rounds");

        var encoders = Encoders;
        var times = encoders.Select(_ => new List<double>()).ToArray();
        var ratios = encoders.Select(_ => new List<double>()).ToArray();
        var sizes = new long[encoders.Length];
        var exact = new bool[encoders.Length];
        for (int e = 0; e < encoders.Length; e++)
        {
            // The check (and the warm-up): every file decodes to the golden's pixels.
            exact[e] = true;
            foreach (var image in images)
            {
                var png = encoders[e].Encode(image);
                sizes[e] += png.Length;
                exact[e] &= Png.Decode(png, "encoded").SameAs(image);
            }
        }
        for (int round = 0; round < rounds; round++)
        {
            var seconds = new double[encoders.Length];
            // Alternate the order so that no encoder always follows the same one.
            var order = Enumerable.Range(0, encoders.Length).ToArray();
            if (round % 2 == 1) Array.Reverse(order);
            foreach (int e in order)
            {
                GC.Collect();
                var clock = Stopwatch.StartNew();
                foreach (var image in images) encoders[e].Encode(image);
                seconds[e] = clock.Elapsed.TotalSeconds;
                times[e].Add(seconds[e]);
            }
            for (int e = 0; e < encoders.Length; e++) ratios[e].Add(seconds[e] / seconds[0]);
            Console.Error.WriteLine($"round {round + 1}: " + string.Join(" ", seconds.Select(s => s.ToString("F2", CultureInfo.InvariantCulture))));
        }
        Console.WriteLine("| encoder | all goldens (median) | per image | time / stb | bytes | bytes / stb | decodes to the same RGBA |");
        Console.WriteLine("|---|---:|---:|---:|---:|---:|---|");
        for (int e = 0; e < encoders.Length; e++)
        {
            double median = Median(times[e]);
            Console.WriteLine(string.Create(CultureInfo.InvariantCulture,
                $"| {encoders[e].Name} | {median:F2} s | {median * 1000 / images.Length:F1} ms | {Median(ratios[e]):F2} | {sizes[e] / 1e6:F1} MB | {(double)sizes[e] / sizes[0]:F2} | {(exact[e] ? "yes" : "NO")} |"));
        }
        return exact.All(x => x) ? 0 : 1;
    }

    static double Median(List<double> values)
    {
        var sorted = values.Order().ToArray();
        return sorted.Length % 2 == 1 ? sorted[sorted.Length / 2] : (sorted[sorted.Length / 2 - 1] + sorted[sorted.Length / 2]) / 2;
    }
}
