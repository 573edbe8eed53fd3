# The student template's CI: every push builds the student's exercises against GameFramework, checks them with the
# companion's grader, and uploads the report with its machine-readable result.json as the artifact "check-result".
# The student's repository is a copy of the companion's Exercises/ folder and holds no reference solution: the job
# checks it out as MyExercises/ and the public companion beside it as OpenGL1X/, where Exercises.csproj looks for
# GameFramework. An instructor downloads the class's artifacts and runs `check --merge` on them (docs/exercises.md,
# "Grading a class in the students' CI").
name: check
on: [push, pull_request, workflow_dispatch]
jobs:
  check:
    runs-on: ubuntu-latest
    container: debian:bookworm
    env:
      # The grader the class uses: set the repository variables to pin a fork, a tag or a commit.
      COMPANION: ${{ vars.OPENGL1X_REPOSITORY || 'OpenGL1X/OpenGL1X' }}
      COMPANION_REF: ${{ vars.OPENGL1X_REF || 'main' }}
      DOTNET_CLI_TELEMETRY_OPTOUT: "1"
      DOTNET_NOLOGO: "1"
    steps:
      - run: apt-get update -qq && apt-get install -y -qq git curl ca-certificates libicu72 libosmesa6
      - uses: actions/checkout@v4
        with: { path: MyExercises }
      - uses: actions/checkout@v4
        with: { repository: "${{ env.COMPANION }}", ref: "${{ env.COMPANION_REF }}", path: OpenGL1X }
      - name: .NET 10
        run: |
          curl -sSfL https://dot.net/v1/dotnet-install.sh | bash -s -- --channel 10.0 --install-dir /usr/share/dotnet
          ln -sf /usr/share/dotnet/dotnet /usr/local/bin/dotnet
      - run: dotnet build MyExercises/Exercises.csproj -c Release
      - run: dotnet build OpenGL1X/GameApplication/GameApplication.csproj -c Release
      - name: check
        run: >
          dotnet run --no-build -c Release --project OpenGL1X/GameApplication --
          check --all --assembly MyExercises/bin/Release/net10.0/MyExercises.dll
          --student "${{ github.repository_owner }}" --out check-result --junit check-result/junit.xml
      - uses: actions/upload-artifact@v4
        if: always()
        with: { name: check-result, path: check-result/ }
