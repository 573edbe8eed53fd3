using System.Globalization;
using System.Text;

namespace GameFramework;

/// <summary>
/// A mesh read from a Wavefront OBJ file and flattened the way book section 1.10 ("Loading Meshes")
/// does it: OBJ indexes positions, normals and texture coordinates separately, so every triangle
/// corner is copied out into three sequential arrays that <c>GL.DrawArrays</c> can draw as they are.
/// </summary>
public sealed class ObjMesh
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
}

/// <summary>
/// Reads OBJ text: <c>v</c>, <c>vt</c>, <c>vn</c> and <c>f</c> (forms <c>v</c>, <c>v/vt</c>,
/// <c>v/vt/vn</c>, <c>v//vn</c>; 1-based or negative, relative indices; polygons fan-triangulated).
/// Comments, blank lines, CRLF, a byte-order mark, tabs and leading spaces are fine; <c>o</c>, <c>g</c>,
/// <c>s</c>, <c>usemtl</c>, <c>mtllib</c> and the other OBJ statements that do not describe polygons are
/// accepted and ignored. Anything else — a line that is not OBJ, a missing or out-of-range index, a
/// word where a number belongs — is an <see cref="InvalidDataException"/> naming the file and line.
/// </summary>
public static class ObjLoader
{
    /// <summary>Statements of the OBJ format that we read past: grouping, materials, free-form geometry.</summary>
    static readonly HashSet<string> Ignored =
    [
        "o", "g", "s", "usemtl", "mtllib", "l", "p", "vp", "mg", "maplib", "usemap", "lod", "bevel",
        "c_interp", "d_interp", "shadow_obj", "trace_obj", "ctech", "stech", "cstype", "deg", "bmat",
        "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con",
    ];

    /// <exception cref="FileNotFoundException">The file does not exist.</exception>
    /// <exception cref="IOException">The file cannot be opened.</exception>
    /// <exception cref="InvalidDataException">The file is not valid OBJ; the message names file and line.</exception>
    public static ObjMesh Load(string path)
    {
        if (Directory.Exists(path)) throw new IOException($"{path}: is a folder, not an OBJ file");
        StreamReader reader;
        try
        {
            // detectEncodingFromByteOrderMarks drops a UTF-8 (or UTF-16) byte-order mark.
            reader = new StreamReader(path, Encoding.UTF8, detectEncodingFromByteOrderMarks: true);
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
        var block = new char[16_384];
        var line = new System.Text.StringBuilder();
        long read = 0;
        bool afterCarriageReturn = false;
        for (int n; (n = reader.Read(block, 0, block.Length)) > 0;)
        {
            read += n;
            if (read > MaxFileLength) throw state.ErrorAtNextLine($"the file is longer than {MaxFileLength} characters");
            int start = 0;
            for (int i = 0; i < n; i++)
            {
                char c = block[i];
                if (c != '\n' && c != '\r') continue;
                bool secondHalfOfCrLf = afterCarriageReturn && c == '\n' && i == start && line.Length == 0;
                afterCarriageReturn = c == '\r';
                if (secondHalfOfCrLf) { start = i + 1; continue; }
                Append(state, line, block.AsSpan(start, i - start));
                state.LineNumber++;
                state.ParseLine(line.ToString());
                line.Clear();
                start = i + 1;
            }
            if (start < n) afterCarriageReturn = false;
            Append(state, line, block.AsSpan(start, n - start));
        }
        if (line.Length > 0)
        {
            state.LineNumber++;
            state.ParseLine(line.ToString());
        }
        return state.Finish();
    }

    static void Append(ParseState state, System.Text.StringBuilder line, ReadOnlySpan<char> text)
    {
        if (line.Length + text.Length > MaxLineLength)
            throw state.ErrorAtNextLine($"the line is longer than {MaxLineLength} characters (is this an OBJ text file?)");
        line.Append(text);
    }

    public static ObjMesh Parse(string text, string fileName) => Parse(new StringReader(text), fileName);

    sealed class ParseState(string fileName)
    {
        public int LineNumber;
        readonly List<float> vertices = [], normals = [], texCoords = [];
        readonly List<float> vertexData = [], normalData = [], uvData = [];
        int faceCount;
        bool? facesHaveNormals, facesHaveUvs;
        int formLine;

        InvalidDataException Error(string message) => new($"{fileName}:{LineNumber}: {message}");

        /// <summary>An error in the line being read (not yet counted).</summary>
        public InvalidDataException ErrorAtNextLine(string message) => new($"{fileName}:{LineNumber + 1}: {message}");

        public void ParseLine(string line)
        {
            int hash = line.IndexOf('#');
            if (hash >= 0) line = line[..hash];
            // Tabs, several spaces and a trailing '\r' of a CRLF file read on its own all count as blanks.
            var words = line.Split([' ', '\t', '\r', '\f', '\v', '\u00A0', '\uFEFF'], StringSplitOptions.RemoveEmptyEntries);
            if (words.Length == 0) return;
            switch (words[0])
            {
                case "v": ReadFloats(words, 3, 7, "v x y z [w]", vertices, 3); break;
                case "vn": ReadFloats(words, 3, 3, "vn x y z", normals, 3); break;
                // A vt may have a third (w) component; the flattened data keeps u and v only.
                case "vt": ReadFloats(words, 1, 3, "vt u [v [w]]", texCoords, 2); break;
                case "f": ReadFace(words); break;
                default:
                    if (!Ignored.Contains(words[0]))
                        throw Error($"'{Shorten(words[0])}' is not an OBJ statement (expected v, vt, vn, f, o, g, s, usemtl, mtllib or a comment)");
                    break;
            }
        }

        void ReadFloats(string[] words, int min, int max, string form, List<float> into, int keep)
        {
            int count = words.Length - 1;
            if (into.Count / keep >= MaxElements)
                throw Error($"more than {MaxElements} '{words[0]}' statements");
            if (count < min || count > max)
                throw Error($"'{words[0]}' needs {(min == max ? $"{min}" : $"{min} to {max}")} numbers ({form}), found {count}");
            for (int i = 0; i < keep; i++)
                into.Add(i < count ? ParseFloat(words[1 + i]) : 0f);
            for (int i = keep; i < count; i++) ParseFloat(words[1 + i]); // checked, not kept
        }

        float ParseFloat(string word)
        {
            if (!float.TryParse(word, NumberStyles.Float, CultureInfo.InvariantCulture, out float value) || !float.IsFinite(value))
                throw Error($"'{Shorten(word)}' is not a number");
            return value;
        }

        void ReadFace(string[] words)
        {
            if (words.Length < 4) throw Error($"a face needs at least 3 vertices, found {words.Length - 1}");
            var corners = new (int V, int Vt, int Vn)[words.Length - 1];
            bool? hasUv = null, hasNormal = null;
            for (int i = 0; i < corners.Length; i++)
            {
                var parts = words[i + 1].Split('/');
                if (parts.Length > 3 || parts[0].Length == 0)
                    throw Error($"'{Shorten(words[i + 1])}' is not a face vertex (forms: v, v/vt, v/vt/vn, v//vn)");
                int v = Resolve(parts[0], vertices.Count / 3, "vertex", "vertices");
                int vt = parts.Length > 1 && parts[1].Length > 0 ? Resolve(parts[1], texCoords.Count / 2, "texture coordinate", "texture coordinates") : -1;
                if (parts.Length > 2 && parts[2].Length == 0)
                    throw Error($"'{Shorten(words[i + 1])}' ends in '/' without a normal index");
                int vn = parts.Length > 2 ? Resolve(parts[2], normals.Count / 3, "normal", "normals") : -1;
                if ((hasUv ??= vt >= 0) != vt >= 0 || (hasNormal ??= vn >= 0) != vn >= 0)
                    throw Error("the vertices of one face mix forms (all must be v, v/vt, v/vt/vn or v//vn alike)");
                corners[i] = (v, vt, vn);
            }
            // Flattened arrays must line up corner for corner, so every face has to give the same attributes.
            if (facesHaveNormals == null) { facesHaveNormals = hasNormal; facesHaveUvs = hasUv; formLine = LineNumber; }
            else if (facesHaveNormals != hasNormal || facesHaveUvs != hasUv)
                throw Error($"this face {Describe(hasUv!.Value, hasNormal!.Value)} but the face on line {formLine} {Describe(facesHaveUvs!.Value, facesHaveNormals.Value)}");

            if (vertexData.Count / 9 + corners.Length - 2 > MaxTriangles)
                throw Error($"more than {MaxTriangles} triangles");
            // A polygon becomes a fan of triangles around its first corner (right for convex polygons,
            // which is what exporters write).
            for (int i = 1; i + 1 < corners.Length; i++)
                foreach (var c in new[] { corners[0], corners[i], corners[i + 1] })
                {
                    for (int k = 0; k < 3; k++) vertexData.Add(vertices[c.V * 3 + k]);
                    if (c.Vn >= 0) for (int k = 0; k < 3; k++) normalData.Add(normals[c.Vn * 3 + k]);
                    if (c.Vt >= 0) for (int k = 0; k < 2; k++) uvData.Add(texCoords[c.Vt * 2 + k]);
                }
            faceCount++;
        }

        static string Describe(bool uv, bool normal) =>
            (uv, normal) switch
            {
                (true, true) => "has texture coordinates and normals",
                (true, false) => "has texture coordinates and no normals",
                (false, true) => "has normals and no texture coordinates",
                _ => "has neither texture coordinates nor normals",
            };

        /// <summary>OBJ indices are 1-based; negative ones count back from the last element read so far.</summary>
        int Resolve(string word, int defined, string what, string plural)
        {
            if (!int.TryParse(word, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out int index))
                throw Error($"'{Shorten(word)}' is not a {what} index");
            if (index == 0) throw Error($"{what} index 0: OBJ indices start at 1 (or are negative, counting back)");
            int resolved = index > 0 ? index - 1 : defined + index;
            if (resolved < 0 || resolved >= defined)
                throw Error($"{what} index {index} is out of range: {defined} {(defined == 1 ? what : plural)} defined so far");
            return resolved;
        }

        /// <summary>A word of the file as an error quotes it: printable (a NUL or an escape shows as \xNN) and short.</summary>
        static string Shorten(string word) => MessageText.OneLine(word, 40);

        public ObjMesh Finish() => new()
        {
            Positions = [.. vertexData],
            Normals = [.. normalData],
            TexCoords = [.. uvData],
            VertexCount = vertices.Count / 3,
            NormalCount = normals.Count / 3,
            TexCoordCount = texCoords.Count / 2,
            FaceCount = faceCount,
        };
    }
}
