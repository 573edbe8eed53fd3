# The companion's CI, for this repository and every fork: on each push and pull request, .ci/run installs the
# system pieces (Mesa's OSMesa, Xvfb, Chromium), starts a virtual display and runs the README's `dotnet test`.
# It runs in Debian 12, the system the goldens are rendered on (llvmpipe from its Mesa).
name: ci

on:
  push:
  pull_request:

jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:bookworm
    env:
      # Mesa compiles llvmpipe's shaders for every new context (~86 ms a scene when cold); its on-disk cache is kept
      # between runs below (docs/benchmarks.md, "Mesa's shader cache").
      MESA_SHADER_CACHE_DIR: /var/cache/mesa-shader-cache
    steps:
      - name: What checkout and the SDK installer need
        run: |
          apt-get update -qq
          DEBIAN_FRONTEND=noninteractive apt-get install -y -qq git curl ca-certificates libicu72 >/dev/null
      - uses: actions/checkout@v4
      - name: .NET 10 SDK
        run: |
          curl -sSfL https://dot.net/v1/dotnet-install.sh -o /tmp/dotnet-install.sh
          bash /tmp/dotnet-install.sh --channel 10.0 --install-dir /usr/share/dotnet
          ln -sf /usr/share/dotnet/dotnet /usr/local/bin/dotnet
      - name: Mesa's shader cache
        uses: actions/cache@v4
        with:
          path: /var/cache/mesa-shader-cache
          # A new entry after every run (the key is unique), restored from the latest one: the cache follows the scenes.
          key: mesa-shader-cache-bookworm-${{ github.run_id }}-${{ github.run_attempt }}
          restore-keys: mesa-shader-cache-bookworm-
      - name: .ci/run
        run: .ci/run
      - name: Golden failures and window screenshots
        if: failure()
        uses: actions/upload-artifact@v4
        with:
          name: test-output
          path: |
            Tests/bin/Debug/net10.0/golden-failures/
            Tests/TestResults/
          if-no-files-found: ignore
