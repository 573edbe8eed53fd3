using System.Collections.Immutable;
using System.Globalization;
using System.Reflection;
using System.Reflection.Emit;
using System.Reflection.Metadata;
using System.Reflection.Metadata.Ecma335;
using System.Reflection.PortableExecutable;
using System.Security.Cryptography;
using System.Text;

namespace GameApplication.Grading;

/// <summary>
/// Tells an exercise class handed in as the starter left it from one the student worked on, from the assembly's
/// metadata alone (nothing of the student's code runs, nothing is loaded). Each [Exercise] class is reduced to its
/// base class, fields and, per method, the instructions that carry meaning: calls, field and array accesses,
/// constants, strings, arithmetic and arguments, with every member named by type and signature. Left out is what a
/// Debug and a Release build (or two compilers) write differently for the same source: nop, local loads and stores,
/// branches and the comparisons that feed them, dup and pop. A student who adds a call, changes a number, a field
/// or a base class no longer has the starter's fingerprint; recompiling the untouched starter keeps it.
/// The starters' fingerprints are kept in <c>starter-fingerprints.txt</c> beside this file (a test holds it to the
/// repository's Exercises/ built both ways); `fingerprint ASSEMBLY` prints an assembly's.
/// </summary>
public static class StarterFingerprint
{
    /// <summary>The reason a class that is still the starter fails, first in its line of the report.</summary>
    public const string UnchangedReason = "unchanged from the starter";

    /// <summary>The starters' fingerprints, by exercise id, as built from the repository's Exercises/.</summary>
    public static IReadOnlyDictionary<string, string> Starters { get; } = LoadStarters();

    static Dictionary<string, string> LoadStarters()
    {
        using var stream = typeof(StarterFingerprint).Assembly.GetManifestResourceStream("starter-fingerprints.txt")
            ?? throw new InvalidOperationException("starter-fingerprints.txt is not embedded in the application");
        using var reader = new StreamReader(stream);
        return Parse(reader.ReadToEnd());
    }

    /// <summary>Reads "id fingerprint" lines; # starts a comment.</summary>
    public static Dictionary<string, string> Parse(string text) =>
        text.Split('\n').Select(l => l.Trim()).Where(l => l.Length > 0 && !l.StartsWith('#'))
            .Select(l => l.Split(' ', 2, StringSplitOptions.TrimEntries))
            .ToDictionary(p => p[0], p => p[1], StringComparer.Ordinal);

    /// <summary>starter-fingerprints.txt for the [Exercise] classes of an assembly: how to write it anew, then its lines in id order.</summary>
    public static string Format(IReadOnlyDictionary<string, string> fingerprints) =>
        """
        # The fingerprints of the untouched starters of Exercises/ (GameApplication/Grading/StarterFingerprint.cs): a class
        # handed in with one of these fails "unchanged from the starter". After changing a starter, write this file anew:
        #   dotnet build Exercises && dotnet run --project GameApplication -- fingerprint Exercises/bin/Debug/net10.0/MyExercises.dll > GameApplication/Grading/starter-fingerprints.txt

        """.ReplaceLineEndings("\n") + string.Concat(fingerprints.OrderBy(p => p.Key, StringComparer.Ordinal).Select(p => $"{p.Key} {p.Value}\n"));

    /// <summary>
    /// The fingerprint of each exercise id's class in the assembly at <paramref name="path"/>; an id marked on several
    /// classes is left out (discovery reports it). Empty for a file that is not a readable .NET assembly.
    /// </summary>
    public static IReadOnlyDictionary<string, string> Of(string path) => Classes(path).ToDictionary(c => c.Key, c => c.Value.Fingerprint, StringComparer.Ordinal);

    /// <summary>The ids whose class in the assembly at <paramref name="path"/> is still the starter, with the class's name.</summary>
    public static IReadOnlyDictionary<string, string> Unchanged(string path) =>
        Classes(path).Where(c => Starters.TryGetValue(c.Key, out var starter) && starter == c.Value.Fingerprint)
            .ToDictionary(c => c.Key, c => c.Value.Name, StringComparer.Ordinal);

    /// <summary>What each id's fingerprint is the hash of, for an instructor asking why a class counts as unchanged.</summary>
    public static IReadOnlyDictionary<string, string> Texts(string path) =>
        Classes(path, text: true).ToDictionary(c => c.Key, c => "\n" + c.Value.Fingerprint, StringComparer.Ordinal);

    /// <summary>Each id's class: its full name and fingerprint (or, with <paramref name="text"/>, what is hashed).</summary>
    static Dictionary<string, (string Name, string Fingerprint)> Classes(string path, bool text = false)
    {
        try
        {
            using var stream = File.OpenRead(path);
            using var pe = new PEReader(stream);
            if (!pe.HasMetadata) return [];
            var reader = pe.GetMetadataReader();
            var marked = new List<(string Id, TypeDefinitionHandle Type)>();
            foreach (var handle in reader.TypeDefinitions)
                if (ExerciseId(reader, reader.GetTypeDefinition(handle)) is { } id) marked.Add((id, handle));
            return marked.GroupBy(m => m.Id).Where(g => g.Count() == 1)
                .ToDictionary(g => g.Key, g => (TypeName(reader, g.Single().Type), text ? Describe(reader, pe, g.Single().Type) : Hash(Describe(reader, pe, g.Single().Type))), StringComparer.Ordinal);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or BadImageFormatException or InvalidOperationException)
        {
            return [];
        }
    }

    /// <summary>"unchanged from the starter (MyExercises.CullingExercise): …", the failure of a class handed in as it was handed out.</summary>
    public static string Reason(string className) => $"{UnchangedReason} ({className}): fill it in, then check again";

    static string? ExerciseId(MetadataReader reader, TypeDefinition type)
    {
        foreach (var handle in type.GetCustomAttributes())
        {
            var attribute = reader.GetCustomAttribute(handle);
            string? name = attribute.Constructor.Kind switch
            {
                HandleKind.MemberReference => reader.GetMemberReference((MemberReferenceHandle)attribute.Constructor).Parent is { Kind: HandleKind.TypeReference } parent
                    ? TypeName(reader, (TypeReferenceHandle)parent) : null,
                HandleKind.MethodDefinition => TypeName(reader, reader.GetMethodDefinition((MethodDefinitionHandle)attribute.Constructor).GetDeclaringType()),
                _ => null,
            };
            if (name != "GameFramework.Exercises.ExerciseAttribute") continue;
            var value = attribute.DecodeValue(new Names(reader, default));
            return value.FixedArguments is [{ Value: string id }] ? id : null;
        }
        return null;
    }

    static string Hash(string description) => Convert.ToHexStringLower(SHA256.HashData(Encoding.UTF8.GetBytes(description)))[..32];

    /// <summary>The class as text: what the fingerprint hashes (nested classes, e.g. a lambda's, included).</summary>
    internal static string Describe(MetadataReader reader, PEReader pe, TypeDefinitionHandle handle)
    {
        var text = new StringBuilder();
        var names = new Names(reader, handle);
        void Type(TypeDefinitionHandle typeHandle, string name)
        {
            var type = reader.GetTypeDefinition(typeHandle);
            text.Append(CultureInfo.InvariantCulture, $"class {name} : {(type.BaseType.IsNil ? "" : names.Of(type.BaseType))}\n");
            foreach (var field in type.GetFields().Select(reader.GetFieldDefinition)
                .Select(f => $"field {reader.GetString(f.Name)} {f.DecodeSignature(names, null)} {(int)(f.Attributes & FieldAttributes.Static)}").Order(StringComparer.Ordinal))
                text.Append(field).Append('\n');
            foreach (var method in type.GetMethods().Select(m => Method(reader, pe, names, reader.GetMethodDefinition(m))).Order(StringComparer.Ordinal))
                text.Append(method);
            foreach (var nested in type.GetNestedTypes())
                Type(nested, name + "/" + reader.GetString(reader.GetTypeDefinition(nested).Name));
        }
        Type(handle, "self");
        return text.ToString();
    }

    static string Method(MetadataReader reader, PEReader pe, Names names, MethodDefinition method)
    {
        var signature = method.DecodeSignature(names, null);
        var text = new StringBuilder().Append(CultureInfo.InvariantCulture, $"method {reader.GetString(method.Name)}({string.Join(",", signature.ParameterTypes)}) {signature.ReturnType} {(int)(method.Attributes & (MethodAttributes.Static | MethodAttributes.Virtual))}\n");
        if (method.RelativeVirtualAddress == 0) return text.ToString();
        var il = pe.GetMethodBody(method.RelativeVirtualAddress).GetILReader();
        var instructions = new List<string>();
        while (il.RemainingBytes > 0)
        {
            var opCode = ReadOpCode(ref il);
            string? operand = opCode.OperandType switch
            {
                OperandType.InlineNone => null,
                OperandType.ShortInlineBrTarget => il.ReadSByte().ToString(CultureInfo.InvariantCulture),
                OperandType.InlineBrTarget => il.ReadInt32().ToString(CultureInfo.InvariantCulture),
                OperandType.ShortInlineI => opCode == OpCodes.Ldc_I4_S ? il.ReadSByte().ToString(CultureInfo.InvariantCulture) : il.ReadByte().ToString(CultureInfo.InvariantCulture),
                OperandType.ShortInlineVar => il.ReadByte().ToString(CultureInfo.InvariantCulture),
                OperandType.InlineVar => il.ReadUInt16().ToString(CultureInfo.InvariantCulture),
                OperandType.InlineI => il.ReadInt32().ToString(CultureInfo.InvariantCulture),
                OperandType.InlineI8 => il.ReadInt64().ToString(CultureInfo.InvariantCulture),
                OperandType.ShortInlineR => il.ReadSingle().ToString("R", CultureInfo.InvariantCulture),
                OperandType.InlineR => il.ReadDouble().ToString("R", CultureInfo.InvariantCulture),
                OperandType.InlineString => reader.GetUserString(MetadataTokens.UserStringHandle(il.ReadInt32())),
                OperandType.InlineSwitch => Switch(ref il),
                OperandType.InlineSig => il.ReadInt32() is var _ ? "sig" : null,
                _ => names.Of(MetadataTokens.EntityHandle(il.ReadInt32())), // method, field, type, token
            };
            if (!Ignored(opCode)) instructions.Add(operand == null ? opCode.Name! : $"{opCode.Name} {operand}");
        }
        // A Debug build stores a field's default value in the constructor (`Grid grid = null!;`); a Release build leaves
        // the field as the runtime zeroed it.
        if (reader.GetString(method.Name) == ".ctor")
            for (int i = instructions.Count - 3; i >= 0; i--)
                if (i + 2 < instructions.Count && instructions[i] == "ldarg.0" && instructions[i + 1] is "ldnull" or "ldc.i4.0" or "ldc.r4 0" or "ldc.r8 0" && instructions[i + 2].StartsWith("stfld ", StringComparison.Ordinal))
                    instructions.RemoveRange(i, 3);
        foreach (var instruction in instructions) text.Append("  ").Append(instruction).Append('\n');
        return text.ToString();
    }

    static string Switch(ref BlobReader il)
    {
        int count = il.ReadInt32();
        for (int i = 0; i < count; i++) il.ReadInt32();
        return count.ToString(CultureInfo.InvariantCulture);
    }

    /// <summary>What a Debug and a Release build of the same source may write differently.</summary>
    static bool Ignored(OpCode opCode) =>
        opCode.OperandType is OperandType.InlineBrTarget or OperandType.ShortInlineBrTarget
        || opCode == OpCodes.Nop || opCode == OpCodes.Dup || opCode == OpCodes.Pop
        || opCode == OpCodes.Ceq || opCode == OpCodes.Cgt || opCode == OpCodes.Cgt_Un || opCode == OpCodes.Clt || opCode == OpCodes.Clt_Un
        || opCode.Name!.StartsWith("ldloc", StringComparison.Ordinal) || opCode.Name.StartsWith("stloc", StringComparison.Ordinal);

    static readonly OpCode[] OneByte = new OpCode[256], TwoByte = new OpCode[256];

    static StarterFingerprint()
    {
        foreach (var field in typeof(OpCodes).GetFields(BindingFlags.Public | BindingFlags.Static))
        {
            var opCode = (OpCode)field.GetValue(null)!;
            ushort value = unchecked((ushort)opCode.Value);
            if (opCode.Size == 1) OneByte[value] = opCode;
            else TwoByte[value & 0xff] = opCode;
        }
    }

    static OpCode ReadOpCode(ref BlobReader il)
    {
        byte first = il.ReadByte();
        return first == 0xfe ? TwoByte[il.ReadByte()] : OneByte[first];
    }

    static string TypeName(MetadataReader reader, EntityHandle handle) => handle.Kind switch
    {
        HandleKind.TypeReference => TypeName(reader, (TypeReferenceHandle)handle),
        HandleKind.TypeDefinition => TypeName(reader, (TypeDefinitionHandle)handle),
        _ => "?",
    };

    static string TypeName(MetadataReader reader, TypeReferenceHandle handle)
    {
        var type = reader.GetTypeReference(handle);
        string name = Qualified(reader.GetString(type.Namespace), reader.GetString(type.Name));
        return type.ResolutionScope.Kind == HandleKind.TypeReference ? TypeName(reader, (TypeReferenceHandle)type.ResolutionScope) + "/" + name : name;
    }

    static string TypeName(MetadataReader reader, TypeDefinitionHandle handle)
    {
        var type = reader.GetTypeDefinition(handle);
        string name = Qualified(reader.GetString(type.Namespace), reader.GetString(type.Name));
        return type.GetDeclaringType() is { IsNil: false } outer ? TypeName(reader, outer) + "/" + name : name;
    }

    static string Qualified(string ns, string name) => ns.Length == 0 ? name : ns + "." + name;

    /// <summary>
    /// Names of types and members as text, the same in every build: the class being described (and its nested
    /// classes) is "self", so renaming its namespace or assembly changes nothing; other types by full name.
    /// </summary>
    sealed class Names(MetadataReader reader, TypeDefinitionHandle self) : ISignatureTypeProvider<string, object?>, ICustomAttributeTypeProvider<string>
    {
        string Definition(TypeDefinitionHandle handle)
        {
            if (handle == self) return "self";
            var type = reader.GetTypeDefinition(handle);
            var outer = type.GetDeclaringType();
            return outer.IsNil ? TypeName(reader, handle) : Definition(outer) + "/" + reader.GetString(type.Name);
        }

        public string Of(EntityHandle handle)
        {
            switch (handle.Kind)
            {
                case HandleKind.TypeDefinition: return Definition((TypeDefinitionHandle)handle);
                case HandleKind.TypeReference: return TypeName(reader, (TypeReferenceHandle)handle);
                case HandleKind.TypeSpecification: return reader.GetTypeSpecification((TypeSpecificationHandle)handle).DecodeSignature(this, null);
                case HandleKind.FieldDefinition:
                {
                    var field = reader.GetFieldDefinition((FieldDefinitionHandle)handle);
                    return $"{Definition(field.GetDeclaringType())}::{reader.GetString(field.Name)}";
                }
                case HandleKind.MethodDefinition:
                {
                    var method = reader.GetMethodDefinition((MethodDefinitionHandle)handle);
                    var signature = method.DecodeSignature(this, null);
                    return $"{Definition(method.GetDeclaringType())}::{reader.GetString(method.Name)}({string.Join(",", signature.ParameterTypes)})";
                }
                case HandleKind.MemberReference:
                {
                    var member = reader.GetMemberReference((MemberReferenceHandle)handle);
                    string parent = member.Parent.Kind is HandleKind.MethodDefinition ? "?" : Of(member.Parent);
                    string signature = member.GetKind() == MemberReferenceKind.Method
                        ? "(" + string.Join(",", member.DecodeMethodSignature(this, null).ParameterTypes) + ")"
                        : " " + member.DecodeFieldSignature(this, null);
                    return $"{parent}::{reader.GetString(member.Name)}{signature}";
                }
                case HandleKind.MethodSpecification:
                {
                    var specification = reader.GetMethodSpecification((MethodSpecificationHandle)handle);
                    return $"{Of(specification.Method)}<{string.Join(",", specification.DecodeSignature(this, null))}>";
                }
                default: return handle.Kind.ToString();
            }
        }

        public string GetPrimitiveType(PrimitiveTypeCode typeCode) => typeCode.ToString();
        public string GetTypeFromDefinition(MetadataReader _, TypeDefinitionHandle handle, byte rawTypeKind) => Definition(handle);
        public string GetTypeFromReference(MetadataReader _, TypeReferenceHandle handle, byte rawTypeKind) => TypeName(reader, handle);
        public string GetTypeFromSpecification(MetadataReader _, object? context, TypeSpecificationHandle handle, byte rawTypeKind) => Of(handle);
        public string GetSZArrayType(string elementType) => elementType + "[]";
        public string GetArrayType(string elementType, ArrayShape shape) => elementType + "[" + new string(',', shape.Rank - 1) + "]";
        public string GetByReferenceType(string elementType) => elementType + "&";
        public string GetPointerType(string elementType) => elementType + "*";
        public string GetPinnedType(string elementType) => elementType + " pinned";
        public string GetGenericInstantiation(string genericType, ImmutableArray<string> typeArguments) => $"{genericType}<{string.Join(",", typeArguments)}>";
        public string GetGenericMethodParameter(object? context, int index) => $"!!{index}";
        public string GetGenericTypeParameter(object? context, int index) => $"!{index}";
        public string GetFunctionPointerType(MethodSignature<string> signature) => $"fnptr({string.Join(",", signature.ParameterTypes)})";
        public string GetModifiedType(string modifier, string unmodifiedType, bool isRequired) => unmodifiedType;
        public string GetSystemType() => "System.Type";
        public bool IsSystemType(string type) => type == "System.Type";
        public PrimitiveTypeCode GetUnderlyingEnumType(string type) => PrimitiveTypeCode.Int32;
        public string GetTypeFromSerializedName(string name) => name;
    }
}
