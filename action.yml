name: shadecheck
description: >-
  Install shadecheck from its Debian package, then lint and validate a folder of GLSL ES shaders,
  check numerically what they draw on Mesa, and upload the findings to code scanning.
  The package is built for Debian 12: run the job in `container: debian:12`.
inputs:
  package:
    description: >-
      The package to install: a path to shadecheck_<version>_amd64.deb, or an https URL of one.
      Empty: the release asset shadecheck_<version>_amd64.deb of the tag vX.Y.Z this action is
      used at (uses: OWNER/shadecheck@v0.1.0).
    required: false
    default: ''
  folder:
    description: The folder of programs (A.vert, A.frag and their scenes) to validate and check.
    required: false
    default: shaders
  backends:
    description: >-
      The backends to check on, separated by spaces or commas: llvmpipe, softpipe, egl, or all
      (llvmpipe and softpipe). Each is one `check --backend`; their results are merged.
    required: false
    default: all
  jobs:
    description: Programs drawn at once (`check --jobs`); 0 is one per core.
    required: false
    default: '0'
  shard:
    description: Check only slice K/N of the programs (`check --shard K/N`); empty checks them all.
    required: false
    default: ''
  upload-sarif:
    description: Upload validate's findings (SARIF 2.1.0) to GitHub code scanning.
    required: false
    default: 'true'
  install-only:
    description: Install shadecheck and stop there (for a job that runs it itself, as a merge).
    required: false
    default: 'false'
outputs:
  sarif:
    description: The SARIF file validate wrote.
    value: shadecheck.sarif
  results:
    description: >-
      The check's results (`check --json`) merged over the backends. With a shard it is not
      written: each backend's slice is in shadecheck-results-BACKEND-KofN.json, for a later job
      to merge with `shadecheck merge`.
    value: shadecheck-results.json
runs:
  using: composite
  steps:
    - name: Install shadecheck
      shell: bash
      env:
        PACKAGE: ${{ inputs.package }}
        ACTION_REPOSITORY: ${{ github.action_repository }}
        ACTION_REF: ${{ github.action_ref }}
      run: |
        set -euo pipefail
        sudo=""; [ "$(id -u)" -ne 0 ] && sudo=sudo
        deb="$PACKAGE"
        if [ -z "$deb" ]; then
          if [[ ! "$ACTION_REF" =~ ^v[0-9] ]]; then
            echo "::error::shadecheck: give the package input, or use the action at a release tag (vX.Y.Z), not '$ACTION_REF'"
            exit 2
          fi
          deb="https://github.com/$ACTION_REPOSITORY/releases/download/$ACTION_REF/shadecheck_${ACTION_REF#v}_amd64.deb"
        fi
        $sudo apt-get update -qq
        if [[ "$deb" == https://* ]]; then
          command -v curl >/dev/null || DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends curl ca-certificates
          curl -fsSL --retry 3 -o "$RUNNER_TEMP/shadecheck.deb" "$deb"
          deb="$RUNNER_TEMP/shadecheck.deb"
        fi
        DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "$(realpath "$deb")"
        shadecheck --version
        if [ -z "$PACKAGE" ] && [ "$(shadecheck --version | head -n 1)" != "shadecheck ${ACTION_REF#v}" ]; then
          echo "::error::shadecheck: the release asset of $ACTION_REF is not version ${ACTION_REF#v}"
          exit 2
        fi
    - name: Validate (lint and SPIR-V)
      id: validate
      if: inputs.install-only != 'true'
      shell: bash
      env:
        FOLDER: ${{ inputs.folder }}
      run: |
        status=0
        shadecheck validate --format sarif "$FOLDER" > shadecheck.sarif || status=$?
        echo "status=$status" >> "$GITHUB_OUTPUT"
    - name: Check numerically
      id: check
      if: inputs.install-only != 'true'
      shell: bash
      env:
        FOLDER: ${{ inputs.folder }}
        BACKENDS: ${{ inputs.backends }}
        JOBS: ${{ inputs.jobs }}
        SHARD: ${{ inputs.shard }}
      run: |
        status=0
        files=()
        slice="${SHARD:+-${SHARD/\//of}}"
        for backend in ${BACKENDS//,/ }; do
          shadecheck check "$FOLDER" --backend "$backend" --jobs "$JOBS" ${SHARD:+--shard "$SHARD"} \
            --json "shadecheck-results-$backend$slice.json" --junit "shadecheck-junit-$backend$slice.xml" || status=$?
          files+=("shadecheck-results-$backend$slice.json")
        done
        # A shard is one slice of the set: the job that has every slice merges them.
        if [ -z "$SHARD" ] && [ ${#files[@]} -gt 0 ]; then
          shadecheck merge "${files[@]}" --json shadecheck-results.json || status=$?
        fi
        echo "status=$status" >> "$GITHUB_OUTPUT"
    - name: Upload the findings to code scanning
      if: always() && inputs.upload-sarif == 'true' && inputs.install-only != 'true'
      uses: github/codeql-action/upload-sarif@v3
      with:
        sarif_file: shadecheck.sarif
        category: shadecheck
    - name: Fail on findings
      if: always() && inputs.install-only != 'true'
      shell: bash
      env:
        VALIDATE: ${{ steps.validate.outputs.status }}
        CHECK: ${{ steps.check.outputs.status }}
      run: |
        echo "validate exited $VALIDATE, check exited $CHECK"
        [ "$VALIDATE" = 0 ] && [ "$CHECK" = 0 ]
