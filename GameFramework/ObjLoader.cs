using System.Globalization;
using System.Text;

namespace GameFramework;

/// <summary>
/// A mesh read from a Wavefront OBJ file and flattened the way book section 1.10 ("Loading Meshes")
/// does it: OBJ indexes positions, normals and texture coordinates separately, so every triangle
/// corner is copied out into three sequential arrays that <c>GL.DrawArrays</c> can draw as they are.
/// </summary>
public sealed record ObjMesh
{
    /// <summary>x, y, z of every triangle corner, three corners per triangle.</summary>
    public required float[] Positions { get; init; }
    /// <summary>x, y, z per corner, or empty when the faces give no normals.</summary>
    public required float[] Normals { get; init; }
    /// <summary>u, v per corner, or empty when the faces give no texture coordinates.</summary>
    public required float[] TexCoords { get; init; }

    /// <summary>Statement counts of the file: <c>v</c>, <c>vn</c>, <c>vt</c> lines and <c>f</c> lines.</summary>
    public int VertexCount { get; init; }
    public int NormalCount { get; init; }
    public int TexCoordCount { get; init; }
    public int FaceCount { get; init; }

    /// <summary>Triangles after polygons have been split into fans.</summary>
    public int TriangleCount => Positions.Length / 9;
    public bool HasNormals => Normals.Length > 0;
    public bool HasTexCoords => TexCoords.Length > 0;

    /// <summary>
    /// What was read past or made up, one line each, naming the file and the first line concerned: statements this
    /// reader does not know (skipped), lines, points, curves and surfaces (not drawn), corners a face of mixed forms
    /// leaves without a normal or texture coordinate (filled in). The loader writes nothing itself; a program shows
    /// these to its user as it sees fit.
    /// </summary>
    public IReadOnlyList<string> Warnings { get; init; } = [];
}

/// <summary>
/// Reads OBJ text: <c>v</c>, <c>vt</c>, <c>vn</c> and <c>f</c> (corners <c>v</c>, <c>v/vt</c>,
/// <c>v/vt/vn</c>, <c>v//vn</c>, mixed as other readers take them; 1-based or negative, relative indices;
/// polygons fan-triangulated). Comments, blank lines, CRLF, a byte-order mark, tabs and leading spaces are fine;
/// <c>o</c>, <c>g</c>, <c>s</c>, <c>usemtl</c>, <c>mtllib</c> and the other statements about grouping and display
/// are read past; lines, points, curves and surfaces, and statements this reader does not know, are read past with
/// a warning in <see cref="ObjMesh.Warnings"/>. A line that is not OBJ text, a missing or out-of-range index, a
/// word where a number belongs is an <see cref="InvalidDataException"/> naming the file and line.
/// </summary>
public static class ObjLoader
{
    /// <summary>Statements of the OBJ format about grouping, materials and display, which change nothing we draw: read past.</summary>
    static readonly HashSet<string> Ignored =
    [
        "o", "g", "s", "usemtl", "mtllib", "mg", "maplib", "usemap", "lod", "bevel",
        "c_interp", "d_interp", "shadow_obj", "trace_obj", "ctech", "stech",
    ];

    /// <summary>Statements of the OBJ format for geometry other than polygons (lines, points, free-form curves and
    /// surfaces): read past with a warning, as they are not drawn.</summary>
    static readonly HashSet<string> NotDrawn =
    [
        "l", "p", "vp", "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con",
    ];

    /// <summary>The sets above, looked up by a span of the line without making a string of it.</summary>
    static readonly HashSet<string>.AlternateLookup<ReadOnlySpan<char>> IgnoredLookup = Ignored.GetAlternateLookup<ReadOnlySpan<char>>(),
        NotDrawnLookup = NotDrawn.GetAlternateLookup<ReadOnlySpan<char>>();

    /// <summary>What separates words: tabs, several spaces and a trailing '\r' of a CRLF file read on its own all count as blanks.</summary>
    static readonly System.Buffers.SearchValues<char> Blanks = System.Buffers.SearchValues.Create(" \t\r\f\v\u00A0\uFEFF");

    /// <summary>What a statement keyword is made of.</summary>
    static readonly System.Buffers.SearchValues<char> KeywordCharacters =
        System.Buffers.SearchValues.Create("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_");

    /// <exception cref="FileNotFoundException">The file does not exist.</exception>
    /// <exception cref="IOException">The file cannot be opened.</exception>
    /// <exception cref="InvalidDataException">The file is not valid OBJ; the message names file and line.</exception>
    public static ObjMesh Load(string path)
    {
        if (Directory.Exists(path)) throw new IOException($"{path}: is a folder, not an OBJ file");
        StreamReader reader;
        try
        {
            // detectEncodingFromByteOrderMarks drops a UTF-8 (or UTF-16) byte-order mark; 64 KiB reads, not 1 KiB.
            reader = new StreamReader(path, Encoding.UTF8, detectEncodingFromByteOrderMarks: true, bufferSize: 1 << 16);
        }
        catch (Exception e) when (e is FileNotFoundException or DirectoryNotFoundException)
        {
            throw new FileNotFoundException($"{path}: no such OBJ file", path);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or ArgumentException or NotSupportedException)
        {
            throw new IOException($"{path}: cannot open OBJ file: {e.Message}");
        }
        using (reader) return Parse(reader, path);
    }

    /// <summary>The longest line read, in characters: a face of thousands of corners fits; a binary file or /dev/zero does not.</summary>
    public const int MaxLineLength = 65_536;
    /// <summary>The most characters read from one file (1 GiB of ASCII).</summary>
    public const long MaxFileLength = 1L << 30;
    /// <summary>The most <c>v</c>, <c>vt</c> or <c>vn</c> statements (each kind) and the most triangles: about 1 GB of
    /// flattened vertex data at most, and every count and byte size that reaches GL fits an <c>int</c>.</summary>
    public const int MaxElements = 5_000_000, MaxTriangles = 5_000_000;

    /// <summary>Parses OBJ text; <paramref name="fileName"/> is only used in error messages.</summary>
    /// <exception cref="InvalidDataException">A line is not valid OBJ, or a limit above is passed.</exception>
    public static ObjMesh Parse(TextReader reader, string fileName)
    {
        var state = new ParseState(fileName);
        // The book's loop skipped short lines with `continue` before reading the next one and so never
        // ended; here the lines come from one loop over the text, read in blocks, so that a line without
        // end (a binary file, /dev/zero) is an error after MaxLineLength characters, not all memory.
        // Lines are parsed where they lie in the block (no string per line or per word); the unfinished
        // line at the end of a block moves to the front before the next read, so the block has room for
        // the longest line and a read of 64 Ki characters after it.
        var block = new char[MaxLineLength + (1 << 16)];
        int filled = 0;
        long read = 0;
        bool afterCarriageReturn = false;
        for (int n; (n = reader.Read(block, filled, block.Length - filled)) > 0;)
        {
            read += n;
            if (read > MaxFileLength) throw state.ErrorAtNextLine($"the file is longer than {MaxFileLength} characters");
            int end = filled + n, start = 0;
            while (true)
            {
                int i = block.AsSpan(start, end - start).IndexOfAny('\n', '\r');
                if (i < 0) break;
                i += start;
                char c = block[i];
                bool secondHalfOfCrLf = afterCarriageReturn && c == '\n' && i == start;
                afterCarriageReturn = c == '\r';
                if (!secondHalfOfCrLf)
                {
                    CheckLength(state, i - start);
                    state.LineNumber++;
                    state.ParseLine(block.AsSpan(start, i - start));
                }
                start = i + 1;
            }
            if (start < end) afterCarriageReturn = false;
            CheckLength(state, end - start);
            block.AsSpan(start, end - start).CopyTo(block);
            filled = end - start;
        }
        if (filled > 0)
        {
            state.LineNumber++;
            state.ParseLine(block.AsSpan(0, filled));
        }
        return state.Finish();
    }

    static void CheckLength(ParseState state, int length)
    {
        if (length > MaxLineLength)
            throw state.ErrorAtNextLine($"the line is longer than {MaxLineLength} characters (is this an OBJ text file?)");
    }

    public static ObjMesh Parse(string text, string fileName) => Parse(new StringReader(text), fileName);

    /// <summary>An array that grows by doubling, read back in place.</summary>
    struct Growing<T>()
    {
        T[] items = new T[64];
        public int Count { get; private set; }

        public void Add(T item)
        {
            if (Count == items.Length) Array.Resize(ref items, items.Length * 2);
            items[Count++] = item;
        }

        public void Clear() => Count = 0;

        public readonly ReadOnlySpan<T> Items => items.AsSpan(0, Count);
    }

    /// <summary>Corner indices of the triangles, in blocks: appending never copies what is there, and the flattened
    /// arrays are made once at the end at their exact size (allocation about 1.6x the file, not 15x).</summary>
    sealed class Corners
    {
        const int BlockSize = 3 << 15; // whole corners in every block
        readonly List<int[]> blocks = [];
        int used = BlockSize;
        public long Count { get; private set; }

        public void Add(int index)
        {
            if (used == BlockSize) { blocks.Add(new int[BlockSize]); used = 0; }
            blocks[^1][used++] = index;
            Count++;
        }

        public IEnumerable<int[]> Blocks => blocks;
        public int Length(int block) => block < blocks.Count - 1 ? BlockSize : used;
    }

    /// <summary>The first line of a kind of warning and how many lines of that kind there were.</summary>
    struct Occurrences
    {
        public int First, Count;
        public string? Word;

        public void Add(int line, ReadOnlySpan<char> word)
        {
            if (Count++ == 0) { First = line; Word = Shorten(word); }
        }
    }

    /// <summary>A word of the file as a message quotes it: printable (a NUL or an escape shows as \xNN) and short.</summary>
    static string Shorten(ReadOnlySpan<char> word) => MessageText.OneLine(word.ToString(), 40);

    sealed class ParseState(string fileName)
    {
        public int LineNumber;
        Growing<float> vertices = new(), normals = new(), texCoords = new();
        // Three per triangle corner: position, texture coordinate and normal index (-1 where the corner gives none).
        readonly Corners corners = new();
        Growing<(int Start, int Length)> words = new();
        Growing<(int V, int Vt, int Vn)> faceCorners = new();
        int faceCount, triangleCount;
        // The form of the first corner read, and how many corners give a normal or a texture coordinate.
        (bool Uv, bool Normal)? firstForm;
        long cornersWithNormal, cornersWithUv;
        Occurrences unknown, notDrawn, mixed;

        InvalidDataException Error(string message) => new($"{fileName}:{LineNumber}: {message}");

        /// <summary>An error in the line being read (not yet counted).</summary>
        public InvalidDataException ErrorAtNextLine(string message) => new($"{fileName}:{LineNumber + 1}: {message}");

        public void ParseLine(ReadOnlySpan<char> line)
        {
            int hash = line.IndexOf('#');
            if (hash >= 0) line = line[..hash];
            words.Clear();
            for (int i = 0; ;)
            {
                int start = line[i..].IndexOfAnyExcept(Blanks);
                if (start < 0) break;
                start += i;
                int length = line[start..].IndexOfAny(Blanks);
                if (length < 0) length = line.Length - start;
                words.Add((start, length));
                i = start + length;
            }
            if (words.Count == 0) return;
            var first = Word(line, 0);
            if (first.SequenceEqual("v")) ReadFloats(line, 3, 7, "v x y z [w]", ref vertices, 3);
            else if (first.SequenceEqual("vn")) ReadFloats(line, 3, 3, "vn x y z", ref normals, 3);
            // A vt may have a third (w) component; the flattened data keeps u and v only.
            else if (first.SequenceEqual("vt")) ReadFloats(line, 1, 3, "vt u [v [w]]", ref texCoords, 2);
            else if (first.SequenceEqual("f")) ReadFace(line);
            else if (IgnoredLookup.Contains(first)) { }
            else if (NotDrawnLookup.Contains(first)) notDrawn.Add(LineNumber, first);
            // A statement of a later or vendor's OBJ (or a typo) is skipped, as other readers do; a line that does not
            // start with a keyword at all is not OBJ text (a binary file, a file of numbers).
            else if (IsKeyword(first)) unknown.Add(LineNumber, first);
            else throw Error($"'{Shorten(first)}' is not an OBJ statement: a line starts with a keyword (v, vt, vn, f, o, g, ...) or '#' (is this an OBJ text file?)");
        }

        /// <summary>A word as OBJ's statement keywords are: an ASCII letter, then letters, digits or '_'.</summary>
        static bool IsKeyword(ReadOnlySpan<char> word) =>
            char.IsAsciiLetter(word[0]) && !word.ContainsAnyExcept(KeywordCharacters);

        ReadOnlySpan<char> Word(ReadOnlySpan<char> line, int index)
        {
            var (start, length) = words.Items[index];
            return line.Slice(start, length);
        }

        void ReadFloats(ReadOnlySpan<char> line, int min, int max, string form, ref Growing<float> into, int keep)
        {
            int count = words.Count - 1;
            if (into.Count / keep >= MaxElements)
                throw Error($"more than {MaxElements} '{Word(line, 0)}' statements");
            if (count < min || count > max)
                throw Error($"'{Word(line, 0)}' needs {(min == max ? $"{min}" : $"{min} to {max}")} numbers ({form}), found {count}");
            for (int i = 0; i < keep; i++)
                into.Add(i < count ? ParseFloat(Word(line, 1 + i)) : 0f);
            for (int i = keep; i < count; i++) ParseFloat(Word(line, 1 + i)); // checked, not kept
        }

        float ParseFloat(ReadOnlySpan<char> word)
        {
            if (!Numbers.TryParseFloat(word, out float value) || !float.IsFinite(value))
                throw Error($"'{Shorten(word)}' is not a number");
            return value;
        }

        void ReadFace(ReadOnlySpan<char> line)
        {
            if (words.Count < 4) throw Error($"a face needs at least 3 vertices, found {words.Count - 1}");
            faceCorners.Clear();
            for (int i = 1; i < words.Count; i++)
            {
                var word = Word(line, i);
                // word = v[/vt[/vn]]: at most two slashes, a position index always.
                int slash1 = word.IndexOf('/');
                var v = slash1 < 0 ? word : word[..slash1];
                var rest = slash1 < 0 ? [] : word[(slash1 + 1)..];
                int slash2 = slash1 < 0 ? -1 : rest.IndexOf('/');
                var vtText = slash2 < 0 ? rest : rest[..slash2];
                var vnText = slash2 < 0 ? [] : rest[(slash2 + 1)..];
                if ((slash2 >= 0 && vnText.Contains('/')) || v.Length == 0)
                    throw Error($"'{Shorten(word)}' is not a face vertex (forms: v, v/vt, v/vt/vn, v//vn)");
                int vi = Resolve(v, vertices.Count / 3, "vertex", "vertices");
                int vt = slash1 >= 0 && vtText.Length > 0 ? Resolve(vtText, texCoords.Count / 2, "texture coordinate", "texture coordinates") : -1;
                if (slash2 >= 0 && vnText.Length == 0)
                    throw Error($"'{Shorten(word)}' ends in '/' without a normal index");
                int vn = slash2 >= 0 ? Resolve(vnText, normals.Count / 3, "normal", "normals") : -1;
                // Corners may differ in form (f 1/1/1 2//2 3), within a face and between faces, as other readers allow;
                // the first corner that differs from the file's first is named in a warning.
                var form = (vt >= 0, vn >= 0);
                if ((firstForm ??= form) != form) mixed.Add(LineNumber, word);
                faceCorners.Add((vi, vt, vn));
            }

            var face = faceCorners.Items;
            if (triangleCount + face.Length - 2 > MaxTriangles)
                throw Error($"more than {MaxTriangles} triangles");
            // A polygon becomes a fan of triangles around its first corner (right for convex polygons,
            // which is what exporters write).
            for (int i = 1; i + 1 < face.Length; i++)
            {
                Add(face[0]);
                Add(face[i]);
                Add(face[i + 1]);
            }
            triangleCount += face.Length - 2;
            faceCount++;
        }

        void Add((int V, int Vt, int Vn) corner)
        {
            corners.Add(corner.V);
            corners.Add(corner.Vt);
            corners.Add(corner.Vn);
            if (corner.Vt >= 0) cornersWithUv++;
            if (corner.Vn >= 0) cornersWithNormal++;
        }

        /// <summary>OBJ indices are 1-based; negative ones count back from the last element read so far.</summary>
        int Resolve(ReadOnlySpan<char> word, int defined, string what, string plural)
        {
            if (!Numbers.TryParseInt(word, out int index))
                throw Error($"'{Shorten(word)}' is not a {what} index");
            if (index == 0) throw Error($"{what} index 0: OBJ indices start at 1 (or are negative, counting back)");
            int resolved = index > 0 ? index - 1 : defined + index;
            if (resolved < 0 || resolved >= defined)
                throw Error($"{what} index {index} is out of range: {defined} {(defined == 1 ? what : plural)} defined so far");
            return resolved;
        }

        /// <summary>
        /// Every triangle corner copied out of the indexed arrays into the three sequential ones. When some corners give
        /// a normal (or texture coordinate) and others do not, the arrays still hold one per corner: a corner without a
        /// normal takes its triangle's face normal (a zero normal would light it black), one without a texture
        /// coordinate (0, 0).
        /// </summary>
        public ObjMesh Finish()
        {
            int cornerCount = triangleCount * 3;
            var positions = new float[cornerCount * 3];
            var normalData = cornersWithNormal > 0 ? new float[cornerCount * 3] : [];
            var uvData = cornersWithUv > 0 ? new float[cornerCount * 2] : [];
            ReadOnlySpan<float> v = vertices.Items, vn = normals.Items, vt = texCoords.Items;
            int p = 0, block = 0;
            foreach (var indices in corners.Blocks)
            {
                var span = indices.AsSpan(0, corners.Length(block++));
                for (int i = 0; i < span.Length; i += 3, p++)
                {
                    v.Slice(span[i] * 3, 3).CopyTo(positions.AsSpan(p * 3, 3));
                    if (span[i + 1] >= 0) vt.Slice(span[i + 1] * 2, 2).CopyTo(uvData.AsSpan(p * 2, 2));
                    if (span[i + 2] >= 0) vn.Slice(span[i + 2] * 3, 3).CopyTo(normalData.AsSpan(p * 3, 3));
                    else if (normalData.Length > 0) normalData[p * 3] = float.NaN; // filled in below (a file's normals are finite)
                }
            }
            long withoutNormal = normalData.Length > 0 ? cornerCount - cornersWithNormal : 0, withoutUv = uvData.Length > 0 ? cornerCount - cornersWithUv : 0;
            if (withoutNormal > 0)
                for (int t = 0; t < triangleCount; t++)
                    for (int k = t * 3; k < t * 3 + 3; k++)
                        if (float.IsNaN(normalData[k * 3]))
                            (normalData[k * 3], normalData[k * 3 + 1], normalData[k * 3 + 2]) = MeshNormals.Face(positions, t);

            var warnings = new List<string>();
            if (unknown.Count > 0)
                warnings.Add($"{fileName}:{unknown.First}: '{unknown.Word}' is no statement this reader knows: skipped{More(unknown.Count, "unknown statement")}");
            if (notDrawn.Count > 0)
                warnings.Add($"{fileName}:{notDrawn.First}: '{notDrawn.Word}' is not drawn (only faces are){More(notDrawn.Count, "line, point, curve or surface statement")}");
            if (mixed.Count > 0)
            {
                var filled = new List<string>();
                if (withoutNormal > 0) filled.Add($"{withoutNormal} corner(s) without a normal take their triangle's face normal");
                if (withoutUv > 0) filled.Add($"{withoutUv} corner(s) without a texture coordinate take (0, 0)");
                warnings.Add($"{fileName}:{mixed.First}: the face corner '{mixed.Word}' is not of the form of the file's first ({Form(firstForm!.Value)}): {string.Join(", ", filled)}");
            }
            return new()
            {
                Positions = positions,
                Normals = normalData,
                TexCoords = uvData,
                VertexCount = vertices.Count / 3,
                NormalCount = normals.Count / 3,
                TexCoordCount = texCoords.Count / 2,
                FaceCount = faceCount,
                Warnings = warnings,
            };
        }

        static string Form((bool Uv, bool Normal) form) => (form.Uv, form.Normal) switch
        {
            (true, true) => "v/vt/vn",
            (true, false) => "v/vt",
            (false, true) => "v//vn",
            _ => "v",
        };

        static string More(int count, string what) => count > 1 ? $", and {count - 1} more {what} line(s) after it" : "";
    }

    /// <summary>
    /// Numbers as <c>float.TryParse(NumberStyles.Float, invariant)</c> and <c>int.TryParse(AllowLeadingSign,
    /// invariant)</c> read them, with a fast path for the plain forms exporters write (<c>-0.123456</c>, <c>12</c>).
    /// The fast path takes a decimal only when its value is exact in one IEEE float operation (at most 2^24 as an
    /// integer of its digits, times or divided by a power of ten up to 10^10, both exact floats), which IEEE rounds
    /// correctly, as the runtime's parser does; everything else (more digits, other forms, words) goes to the runtime.
    /// </summary>
    static class Numbers
    {
        static readonly float[] PowersOfTen = [1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f];

        public static bool TryParseFloat(ReadOnlySpan<char> s, out float value)
        {
            if (TryFast(s, out value)) return true;
            return float.TryParse(s, NumberStyles.Float, CultureInfo.InvariantCulture, out value);
        }

        static bool TryFast(ReadOnlySpan<char> s, out float value)
        {
            value = 0;
            int i = 0;
            bool negative = false;
            if (i < s.Length && (s[i] == '-' || s[i] == '+')) negative = s[i++] == '-';
            uint mantissa = 0;
            int exponent = 0;
            bool anyDigit = false;
            for (; i < s.Length && char.IsAsciiDigit(s[i]); i++)
            {
                anyDigit = true;
                mantissa = mantissa * 10 + (uint)(s[i] - '0');
                if (mantissa > 1 << 24) return false;
            }
            if (i < s.Length && s[i] == '.')
                for (i++; i < s.Length && char.IsAsciiDigit(s[i]); i++)
                {
                    anyDigit = true;
                    mantissa = mantissa * 10 + (uint)(s[i] - '0');
                    exponent--;
                    if (mantissa > 1 << 24) return false;
                }
            if (!anyDigit) return false;
            if (i < s.Length && (s[i] == 'e' || s[i] == 'E'))
            {
                i++;
                bool negativeExponent = false;
                if (i < s.Length && (s[i] == '-' || s[i] == '+')) negativeExponent = s[i++] == '-';
                int digits = 0, e = 0;
                for (; i < s.Length && char.IsAsciiDigit(s[i]); i++, digits++)
                {
                    if (digits == 3) return false;
                    e = e * 10 + (s[i] - '0');
                }
                if (digits == 0) return false;
                exponent += negativeExponent ? -e : e;
            }
            if (i != s.Length || exponent < -10 || exponent > 10) return false;
            float magnitude = exponent < 0 ? mantissa / PowersOfTen[-exponent] : mantissa * PowersOfTen[exponent];
            value = negative ? -magnitude : magnitude;
            return true;
        }

        public static bool TryParseInt(ReadOnlySpan<char> s, out int value)
        {
            int i = 0;
            bool negative = false;
            if (s.Length > 0 && (s[0] == '-' || s[0] == '+')) { negative = s[0] == '-'; i = 1; }
            // Up to nine digits cannot overflow; longer numbers and anything unusual go to the runtime.
            if (s.Length > i && s.Length - i <= 9)
            {
                int result = 0;
                for (; i < s.Length && char.IsAsciiDigit(s[i]); i++) result = result * 10 + (s[i] - '0');
                if (i == s.Length)
                {
                    value = negative ? -result : result;
                    return true;
                }
            }
            return int.TryParse(s, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out value);
        }
    }
}
