using System.Buffers.Binary;
using System.IO.Compression;
using System.Numerics;
using System.Runtime.InteropServices;

using GameFramework.Imaging;

namespace GameHosting.Imaging;

/// <summary>How hard <see cref="PngWriter"/> compresses: the pixels are the same either way.</summary>
public enum PngCompression
{
    /// <summary>zlib level 1: for renders, reports and screenshots, which are written often and read once.</summary>
    Fast,
    /// <summary>zlib level 6: for goldens, which are written once and kept in the repository.</summary>
    Small,
}

/// <summary>
/// A PNG writer over .NET's own zlib (<see cref="ZLibStream"/>, zlib-ng since .NET 9, on every platform .NET runs
/// on), chosen by measurement over StbImageWriteSharp, SkiaSharp and ImageSharp (docs/benchmarks.md, "PNG
/// encoding"): goldens, screenshots, renders and report frames. Reading PNGs is <see cref="Png"/>'s, in
/// GameFramework, where the texture loaders need it. It writes 8-bit truecolour: RGB when every pixel is opaque (a rendered frame), RGBA otherwise,
/// and filters each row with the filter whose output has the smallest sum of absolute values (the heuristic the
/// PNG specification recommends, as libpng does). Filtering reads only the unfiltered rows, so all five filters
/// are computed with <see cref="Vector{T}"/> a whole register at a time.
/// </summary>
public static class PngWriter
{
    /// <summary>PNG's row filters; <see cref="Adaptive"/> picks one per row.</summary>
    internal enum Filter : byte { None = 0, Sub = 1, Up = 2, Average = 3, Paeth = 4, Adaptive = 255 }

    static ReadOnlySpan<byte> Signature => [0x89, (byte)'P', (byte)'N', (byte)'G', 0x0D, 0x0A, 0x1A, 0x0A];

    public static byte[] Encode(RgbaImage image, PngCompression compression = PngCompression.Fast) =>
        Encode(image, compression == PngCompression.Small ? 6 : 1, Filter.Adaptive);

    /// <summary>Writes <paramref name="image"/> as PNG, creating the folder; under a temporary name first, so an
    /// interrupted write never leaves a truncated PNG under the real name.</summary>
    /// <exception cref="IOException">The path cannot be written; the message names it.</exception>
    public static void Write(string path, RgbaImage image, PngCompression compression = PngCompression.Fast)
    {
        AtomicFile.Write(path, Encode(image, compression));
    }

    /// <summary>The writer with its knobs open, for the benchmark that chose them and for tests.</summary>
    internal static byte[] Encode(RgbaImage image, int zlibLevel, Filter filter, bool? rgb = null)
    {
        bool opaque = rgb ?? IsOpaque(image.Pixels);
        int channels = opaque ? 3 : 4;
        int width = image.Width, height = image.Height;
        int stride = width * channels;

        var output = new MemoryStream(stride * height / 4 + 1024);
        output.Write(Signature);
        Span<byte> header = stackalloc byte[13];
        BinaryPrimitives.WriteInt32BigEndian(header, width);
        BinaryPrimitives.WriteInt32BigEndian(header[4..], height);
        header[8] = 8;                       // bits per channel
        header[9] = (byte)(opaque ? 2 : 6);  // colour type: truecolour, truecolour with alpha
        // header[10..13]: deflate, adaptive filtering, no interlace (all 0)
        WriteChunk(output, "IHDR"u8, header);

        var compressed = new MemoryStream(stride * height / 4 + 1024);
        using (var zlib = new ZLibStream(compressed, new ZLibCompressionOptions { CompressionLevel = zlibLevel }, leaveOpen: true))
        {
            // Rows with `channels` zero bytes in front, so that the left neighbour of every byte is at the same
            // offset and the first pixel needs no special case; the row before the first is all zeros.
            var previous = new byte[channels + stride];
            var current = new byte[channels + stride];
            // One filtered row per filter type, each starting with its filter byte.
            var filtered = new byte[5 * (stride + 1)];
            for (int y = 0; y < height; y++)
            {
                var source = image.Pixels.AsSpan(y * width * 4, width * 4);
                if (opaque) DropAlpha(source, current.AsSpan(channels));
                else source.CopyTo(current.AsSpan(channels));
                zlib.Write(FilterRow(current, previous, channels, stride, filter, filtered));
                (previous, current) = (current, previous);
            }
        }
        WriteChunk(output, "IDAT"u8, compressed.GetBuffer().AsSpan(0, (int)compressed.Length));
        WriteChunk(output, "IEND"u8, []);
        return output.ToArray();
    }

    static bool IsOpaque(byte[] rgba)
    {
        var pixels = MemoryMarshal.Cast<byte, uint>(rgba);
        uint alpha = BitConverter.IsLittleEndian ? 0xFF000000u : 0x000000FFu;
        int i = 0;
        if (Vector.IsHardwareAccelerated)
        {
            var mask = new Vector<uint>(alpha);
            var vectors = MemoryMarshal.Cast<uint, Vector<uint>>(pixels);
            foreach (var v in vectors)
                if (!Vector.EqualsAll(v & mask, mask)) return false;
            i = vectors.Length * Vector<uint>.Count;
        }
        for (; i < pixels.Length; i++)
            if ((pixels[i] & alpha) != alpha) return false;
        return true;
    }

    static void DropAlpha(ReadOnlySpan<byte> rgba, Span<byte> rgb)
    {
        for (int p = 0, q = 0; p < rgba.Length; p += 4, q += 3)
        {
            rgb[q] = rgba[p];
            rgb[q + 1] = rgba[p + 1];
            rgb[q + 2] = rgba[p + 2];
        }
    }

    /// <summary>The filtered row (filter byte first) for <paramref name="current"/>, whose first
    /// <paramref name="bpp"/> bytes are zero padding, as are <paramref name="previous"/>'s.</summary>
    static ReadOnlySpan<byte> FilterRow(byte[] current, byte[] previous, int bpp, int stride, Filter filter, byte[] filtered)
    {
        int size = stride + 1;
        if (filter != Filter.Adaptive)
        {
            var only = filtered.AsSpan(0, size);
            only[0] = (byte)filter;
            Apply(current, previous, bpp, stride, filter, only[1..]);
            return only;
        }
        int best = 0;
        long bestSum = long.MaxValue;
        for (int f = 0; f < 5; f++)
        {
            var row = filtered.AsSpan(f * size, size);
            row[0] = (byte)f;
            Apply(current, previous, bpp, stride, (Filter)f, row[1..]);
            long sum = AbsoluteSum(row[1..]);
            if (sum < bestSum) { bestSum = sum; best = f; }
        }
        return filtered.AsSpan(best * size, size);
    }

    /// <summary>out[i] = x − predictor(a, b, c): x this byte, a the byte one pixel left, b the byte above, c above-left.</summary>
    static void Apply(byte[] current, byte[] previous, int bpp, int stride, Filter filter, Span<byte> output)
    {
        ReadOnlySpan<byte> x = current.AsSpan(bpp, stride), a = current.AsSpan(0, stride);
        ReadOnlySpan<byte> b = previous.AsSpan(bpp, stride), c = previous.AsSpan(0, stride);
        int i = 0, n = Vector<byte>.Count;
        switch (filter)
        {
            case Filter.None:
                x.CopyTo(output);
                return;
            case Filter.Sub:
                for (; i + n <= stride; i += n) (new Vector<byte>(x[i..]) - new Vector<byte>(a[i..])).CopyTo(output[i..]);
                for (; i < stride; i++) output[i] = (byte)(x[i] - a[i]);
                return;
            case Filter.Up:
                for (; i + n <= stride; i += n) (new Vector<byte>(x[i..]) - new Vector<byte>(b[i..])).CopyTo(output[i..]);
                for (; i < stride; i++) output[i] = (byte)(x[i] - b[i]);
                return;
            case Filter.Average:
                for (; i + n <= stride; i += n)
                {
                    Vector.Widen(new Vector<byte>(a[i..]), out var a0, out var a1);
                    Vector.Widen(new Vector<byte>(b[i..]), out var b0, out var b1);
                    var mean = Vector.Narrow((a0 + b0) >> 1, (a1 + b1) >> 1);
                    (new Vector<byte>(x[i..]) - mean).CopyTo(output[i..]);
                }
                for (; i < stride; i++) output[i] = (byte)(x[i] - ((a[i] + b[i]) >> 1));
                return;
            case Filter.Paeth:
                for (; i + n <= stride; i += n)
                {
                    Vector.Widen(new Vector<byte>(a[i..]), out var a0, out var a1);
                    Vector.Widen(new Vector<byte>(b[i..]), out var b0, out var b1);
                    Vector.Widen(new Vector<byte>(c[i..]), out var c0, out var c1);
                    var predictor = Vector.Narrow(Paeth(a0, b0, c0), Paeth(a1, b1, c1));
                    (new Vector<byte>(x[i..]) - predictor).CopyTo(output[i..]);
                }
                for (; i < stride; i++) output[i] = (byte)(x[i] - Paeth(a[i], b[i], c[i]));
                return;
            default:
                throw new ArgumentOutOfRangeException(nameof(filter));
        }
    }

    static Vector<ushort> Paeth(Vector<ushort> a, Vector<ushort> b, Vector<ushort> c)
    {
        var sa = Vector.AsVectorInt16(a);
        var sb = Vector.AsVectorInt16(b);
        var sc = Vector.AsVectorInt16(c);
        // p = a + b − c; the distances of p to a, b and c:
        var pa = Vector.Abs(sb - sc);
        var pb = Vector.Abs(sa - sc);
        var pc = Vector.Abs(sa + sb - sc - sc);
        var takeA = Vector.LessThanOrEqual(pa, pb) & Vector.LessThanOrEqual(pa, pc);
        var takeB = Vector.LessThanOrEqual(pb, pc);
        return Vector.AsVectorUInt16(Vector.ConditionalSelect(takeA, sa, Vector.ConditionalSelect(takeB, sb, sc)));
    }

    static int Paeth(int a, int b, int c)
    {
        int pa = Math.Abs(b - c), pb = Math.Abs(a - c), pc = Math.Abs(a + b - c - c);
        return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
    }

    /// <summary>Σ |byte as signed|: small when the filter predicted well, so zlib finds runs of small values.</summary>
    static long AbsoluteSum(ReadOnlySpan<byte> row)
    {
        long sum = 0;
        int i = 0, n = Vector<byte>.Count;
        while (i + n <= row.Length)
        {
            // |v| as a signed byte is min(v, −v) as an unsigned one; at most 128 per byte, two bytes per 16-bit
            // lane per step, so 255 steps cannot overflow a lane.
            var lanes = Vector<ushort>.Zero;
            for (int steps = 0; steps < 255 && i + n <= row.Length; steps++, i += n)
            {
                var v = new Vector<byte>(row[i..]);
                Vector.Widen(Vector.Min(v, Vector<byte>.Zero - v), out var low, out var high);
                lanes += low + high;
            }
            Vector.Widen(lanes, out var l0, out var l1);
            sum += Vector.Sum(l0 + l1);
        }
        for (; i < row.Length; i++) sum += Math.Min(row[i], (byte)-row[i]);
        return sum;
    }

    static void WriteChunk(Stream output, ReadOnlySpan<byte> type, ReadOnlySpan<byte> data)
    {
        Span<byte> word = stackalloc byte[4];
        BinaryPrimitives.WriteInt32BigEndian(word, data.Length);
        output.Write(word);
        output.Write(type);
        output.Write(data);
        uint crc = Crc32.Update(Crc32.Update(0xFFFFFFFFu, type), data) ^ 0xFFFFFFFFu;
        BinaryPrimitives.WriteUInt32BigEndian(word, crc);
        output.Write(word);
    }

    /// <summary>The CRC-32 of PNG chunks (ISO 3309, polynomial 0xEDB88320 reflected), eight bytes a step.</summary>
    static class Crc32
    {
        static readonly uint[] Table = MakeTable();

        static uint[] MakeTable()
        {
            var table = new uint[8 * 256];
            for (uint n = 0; n < 256; n++)
            {
                uint c = n;
                for (int k = 0; k < 8; k++) c = (c & 1) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
                table[n] = c;
            }
            for (int t = 1; t < 8; t++)
                for (int n = 0; n < 256; n++)
                    table[t * 256 + n] = (table[(t - 1) * 256 + n] >> 8) ^ table[table[(t - 1) * 256 + n] & 0xFF];
            return table;
        }

        public static uint Update(uint crc, ReadOnlySpan<byte> data)
        {
            var t = Table;
            int i = 0;
            for (; i + 8 <= data.Length; i += 8)
            {
                uint low = crc ^ BinaryPrimitives.ReadUInt32LittleEndian(data[i..]);
                uint high = BinaryPrimitives.ReadUInt32LittleEndian(data[(i + 4)..]);
                crc = t[7 * 256 + (low & 0xFF)] ^ t[6 * 256 + ((low >> 8) & 0xFF)] ^ t[5 * 256 + ((low >> 16) & 0xFF)] ^ t[4 * 256 + (low >> 24)]
                    ^ t[3 * 256 + (high & 0xFF)] ^ t[2 * 256 + ((high >> 8) & 0xFF)] ^ t[256 + ((high >> 16) & 0xFF)] ^ t[high >> 24];
            }
            for (; i < data.Length; i++) crc = t[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
            return crc;
        }
    }
}
