#!/usr/bin/env python3
"""The GitHub Action (action.yml): its inputs, and its steps' scripts run as the runner runs them.

The scripts take their inputs from the environment (`env:`), so they are run here with bash,
with the built CLI first on PATH and GITHUB_OUTPUT and RUNNER_TEMP in a scratch folder: validate
and check on the chapter over two backends and a shard must pass, write SARIF and merged
results, and leave the last step passing; on a copy of the chapter with a broken shader validate's
findings must make the last step fail. The install step is run only as far as it goes without apt-get: used at a ref
that is no release tag and given no package, it must stop with exit 2.

    action_test.py --source . --cli build/bin/shadecheck --work build/tests/package/action
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

failures = []


def expect(condition, what):
    if not condition:
        failures.append(what)
    return condition


def run_step(step, env, cwd):
    """One `run:` step in bash -e, as the runner runs `shell: bash`; its outputs and result."""
    output = cwd / "github_output"
    output.write_text("")
    full = dict(os.environ, **env, GITHUB_OUTPUT=str(output), RUNNER_TEMP=str(cwd))
    result = subprocess.run(["bash", "--noprofile", "--norc", "-eo", "pipefail", "-c", step["run"]],
                            env=full, cwd=cwd, capture_output=True, text=True)
    outputs = dict(line.split("=", 1) for line in output.read_text().splitlines() if "=" in line)
    return result, outputs


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True, type=Path)
    parser.add_argument("--cli", required=True, type=Path)
    parser.add_argument("--work", required=True, type=Path)
    args = parser.parse_args()
    source = args.source.resolve()
    action = yaml.safe_load((source / "action.yml").read_text())
    expect(action["runs"]["using"] == "composite", "action.yml is not a composite action")
    for name in ["package", "folder", "backends", "jobs", "shard", "upload-sarif", "install-only"]:
        expect(name in action["inputs"], f"action.yml has no input '{name}'")
    steps = {s["name"]: s for s in action["runs"]["steps"]}
    install = steps["Install shadecheck"]
    validate = steps["Validate (lint and SPIR-V)"]
    check = steps["Check numerically"]
    verdict = steps["Fail on findings"]
    upload = steps["Upload the findings to code scanning"]
    expect(upload.get("uses", "").startswith("github/codeql-action/upload-sarif@"),
           "the SARIF upload step does not use upload-sarif")
    expect(upload["with"]["sarif_file"] == "shadecheck.sarif",
           "the upload step does not upload what validate writes")

    path = f"{args.cli.resolve().parent}:{os.environ['PATH']}"

    def scenario(name, folder, backends, shard):
        work = args.work.resolve() / name
        shutil.rmtree(work, ignore_errors=True)
        work.mkdir(parents=True)
        if folder == "broken":
            # The chapter with the first two ';' taken out of one fragment shader.
            shutil.copytree(source / "shaders", work / "shaders", symlinks=True,
                            ignore=shutil.ignore_patterns("errata", "examples", "extremes"))
            frag = work / "shaders" / "LightedCube.frag"
            frag.write_text(frag.read_text().replace(";", "", 2))
        else:
            (work / "shaders").symlink_to(source / folder)
        inputs = {"PATH": path, "FOLDER": "shaders", "BACKENDS": backends, "JOBS": "2",
                  "SHARD": shard}
        v, v_out = run_step(validate, inputs, work)
        c, c_out = run_step(check, inputs, work)
        f, _ = run_step(verdict, {"VALIDATE": v_out.get("status", ""),
                                  "CHECK": c_out.get("status", "")}, work)
        return work, (v, v_out), (c, c_out), f

    work, (v, v_out), (c, c_out), f = scenario("chapter", "shaders", "llvmpipe, softpipe", "1/3")
    expect(v.returncode == 0 and v_out.get("status") == "0",
           f"validate step on the chapter: {v.returncode} {v_out} {v.stderr}")
    sarif = json.loads((work / "shadecheck.sarif").read_text())
    expect(sarif.get("version") == "2.1.0" and sarif["runs"][0]["results"] == [],
           "validate's SARIF on the chapter is not SARIF 2.1.0 with no result")
    expect(c.returncode == 0 and c_out.get("status") == "0",
           f"check step on the chapter: {c.returncode} {c_out} {c.stdout}{c.stderr}")
    # Shard 1 of 3 of nine programs is three, on each backend; a shard is not merged.
    for backend in ["llvmpipe", "softpipe"]:
        results = json.loads((work / f"shadecheck-results-{backend}-1of3.json").read_text())
        expect(results["summary"]["runs"] == 3 and results["summary"]["passed"] == 3,
               f"{backend}'s slice: {results.get('summary')}")
    expect(not (work / "shadecheck-results.json").exists(), "a shard's results were merged")
    expect(f.returncode == 0, f"the last step fails on a clean chapter: {f.stdout}{f.stderr}")

    work, _, (c, c_out), f = scenario("all", "shaders", "llvmpipe softpipe", "")
    merged = json.loads((work / "shadecheck-results.json").read_text())
    expect(c_out.get("status") == "0" and merged["summary"]["runs"] == 18 and
           merged["summary"]["passed"] == 18, f"merged results: {merged.get('summary')}")

    work, (v, v_out), _, f = scenario("broken", "broken", "llvmpipe", "")
    expect(v.returncode == 0 and v_out.get("status") == "1",
           f"validate step on a broken shader: {v.returncode} {v_out} {v.stderr}")
    results = json.loads((work / "shadecheck.sarif").read_text())["runs"][0]["results"]
    expect(any(r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] ==
               "shaders/LightedCube.frag" for r in results if r.get("locations")),
           f"validate's SARIF does not name the broken shader: {results}")
    expect(f.returncode != 0, "the last step passes although validate found errors")

    scratch = args.work.resolve() / "install"
    shutil.rmtree(scratch, ignore_errors=True)
    scratch.mkdir(parents=True)
    i, _ = run_step(install, {"PACKAGE": "", "ACTION_REPOSITORY": "o/shadecheck",
                              "ACTION_REF": "main", "PATH": path}, scratch)
    expect(i.returncode == 2 and "give the package input" in i.stdout,
           f"install without a package at a branch: {i.returncode} {i.stdout}{i.stderr}")

    for message in failures:
        print("FAILED: " + message, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
