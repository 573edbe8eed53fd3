using Tests.Support;
using GameHosting;

// Fixtures run two at a time (the machine CI runs on has two cores): each thread renders in a GL context of its own
// (TestRender, OffscreenHost) and scenes find their TextureManager and MeshManager per thread. The tests within a
// fixture run one after the other; a fixture that needs the process to itself (the X display, Console.SetOut,
// timing-sensitive student processes) says [NonParallelizable].
[assembly: Parallelizable(ParallelScope.Fixtures)]
[assembly: LevelOfParallelism(2)]

namespace Tests;

/// <summary>Once per run: an empty failure folder, so its pictures and index.html speak of this run only.</summary>
[SetUpFixture]
public class RunSetup
{
    [OneTimeSetUp]
    public void ClearPreviousFailures()
    {
        if (Directory.Exists(GoldenComparer.FailureRoot)) Directory.Delete(GoldenComparer.FailureRoot, recursive: true);
    }
}
