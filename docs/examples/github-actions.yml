# An example GitHub Actions workflow for the shader CI check (docs/ci.md, "GitHub Actions").
# Copy it to .github/workflows/shaders.yml, with OWNER the account that holds shadecheck. The
# shadecheck action installs its Debian package (built for Debian 12, hence the container),
# validates every program, uploads the SARIF to code scanning and checks numerically.
name: shaders

on:
  push:
  pull_request:

permissions:
  contents: read

jobs:
  # The check spread over machines: one job a shard, each on both backends.
  shaders:
    runs-on: ubuntu-latest
    container: debian:12
    permissions:
      contents: read
      security-events: write   # upload-sarif: the findings in the Security tab and on the diff
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3]
    steps:
      - uses: actions/checkout@v4
      - uses: OWNER/shadecheck@v0.1.0
        with:
          folder: shaders
          backends: llvmpipe softpipe
          jobs: 0
          shard: ${{ matrix.shard }}/3
          upload-sarif: ${{ matrix.shard == 1 }}   # every shard validates the same programs
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: results-${{ matrix.shard }}
          path: shadecheck-results-*.json

  # The slices come together in one result, as one check of every program would give it.
  merge:
    needs: shaders
    if: always()
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/download-artifact@v4
        with:
          pattern: results-*
          merge-multiple: true
      - uses: OWNER/shadecheck@v0.1.0
        with:
          install-only: true
      - name: Merge
        run: shadecheck merge shadecheck-results-*.json --json results.json
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: results
          path: results.json
