using Tests.Support;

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
