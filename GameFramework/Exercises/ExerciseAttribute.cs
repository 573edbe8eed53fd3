namespace GameFramework.Exercises;

/// <summary>
/// Marks a student's <see cref="Game"/> subclass as the implementation of an exercise of the catalogue,
/// for example <c>[Exercise("polygon-modes")]</c>. The class needs a public parameterless constructor.
/// </summary>
[AttributeUsage(AttributeTargets.Class, AllowMultiple = false, Inherited = false)]
public sealed class ExerciseAttribute(string id) : Attribute
{
    /// <summary>The exercise's scene id, as `list` prints it.</summary>
    public string Id { get; } = id;
}
