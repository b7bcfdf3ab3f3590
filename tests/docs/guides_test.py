#!/usr/bin/env python3
"""Every command README.md and docs/guide-*.md show is run, and its output compared with the page.

A page shows a command as an indented line "$ COMMAND", followed by the lines it prints; README's
```sh blocks hold commands alone. Each command runs in bash on a terminal (a pty, so that
standard output and standard error interleave as a reader sees them), with the built CLI first
on PATH, CI=true and NO_COLOR set, in a scratch folder per page where shaders/ and tests/ are the
repository's. The commands of a page run in order in that folder, so a later command sees
what an earlier one wrote. The output must match line by line, where a line "..." stands for
any number of lines and a time in seconds ("(8.49 s)", "took 8.49 s") for any time.

A few commands run on a copy the page's text describes (FIXTURES). The commands that need root
and the network are not run, and are named in SKIPPED; a page command that is neither run nor
named there fails the test.

    guides_test.py --source . --cli build/bin/shadecheck --work build/tests/docs
"""
import argparse
import os
import pty
import re
import shutil
import subprocess
import sys
from pathlib import Path

# Commands not run: each installs packages with apt-get (root, network), and scripts/test.sh
# also runs this test suite.
SKIPPED = {
    "scripts/main.sh": "apt-get install (root, network), then the whole build",
    "scripts/test.sh": "apt-get install (root, network), the build, and every test, this one too",
    "./scripts/setup.sh && cmake --install build --prefix /usr/local":
        "apt-get install (root, network), and an install into /usr/local",
}

CLAMP = "max(dot(u_LightDirection, normal), 0.0)"


def clamp_dropped(folder, source):
    """shaders/ as the guide describes it: the chapter's LightedCube, its clamp lost."""
    (folder / "shaders").unlink()
    (folder / "shaders").mkdir()
    for suffix in [".vert", ".frag", ".scene.toml"]:
        shutil.copy(source / "shaders" / f"LightedCube{suffix}", folder / "shaders")
    vert = folder / "shaders" / "LightedCube.vert"
    text = vert.read_text()
    assert CLAMP in text, "the chapter's LightedCube.vert no longer has the clamp the guide drops"
    vert.write_text(text.replace(CLAMP, "dot(u_LightDirection, normal)"))


def lighted_cube_only(folder, source):
    """'A directory holding a copy of LightedCube': the command's own folder."""
    for suffix in [".vert", ".frag", ".scene.toml"]:
        shutil.copy(source / "shaders" / f"LightedCube{suffix}", folder)


def shader_library(folder, source):
    """'A folder lib/ with one program in lib/lit/ and a shader whose uniform SPIRV-Cross would
    rename'."""
    (folder / "lib" / "lit").mkdir(parents=True)
    for suffix in [".vert", ".frag"]:
        shutil.copy(source / "tests" / "port" / "inputs" / f"proof_program{suffix}",
                    folder / "lib" / "lit")
    (folder / "lib" / "samp.frag").write_text(
        "precision mediump float;\nuniform float sample;\n"
        "void main() {\n  gl_FragColor = vec4(sample);\n}\n")


# (page, command): the fixture it runs on, made in the page's folder before it runs.
FIXTURES = {
    ("guide-porting.md", "shadecheck port lib --target glsl330 --out-dir out --json summary.json "
                         "--prove"): shader_library,
    ("guide-shader-ci.md", "GITHUB_ACTIONS=true shadecheck validate -Werror shaders"):
        clamp_dropped,
    ("guide-porting.md", "shadecheck check . --backend llvmpipe --port glsl330"): lighted_cube_only,
}
# After a fixture the page's folder is made anew for the commands that follow.
RESTORE_AFTER = {
    ("guide-shader-ci.md",
     "shadecheck validate --format codequality shaders | jq '.[0] | {check_name, location, severity}'"),
}

TIME = re.compile(r"\d+(\.\d+)? s\b")
TIMING_FIELD = re.compile(r'("(?:wall_seconds|timing_seconds|timing_ms)":) [0-9.e+-]+')
# jq colours its output on a terminal, whatever NO_COLOR says.
ANSI = re.compile(r"\x1b\[[0-9;]*m")


def examples(page):
    """[(command, expected lines or None)] of a page, in order."""
    found = []
    lines = page.read_text().splitlines()
    in_sh = False
    for i, line in enumerate(lines):
        if line.startswith("```"):
            in_sh = line.strip() == "```sh" and not in_sh
            continue
        if in_sh:
            command = line.split("#", 1)[0].strip()
            if command:
                found.append((command, None))
            continue
        if line.startswith("    $ "):
            expected = []
            for k, next_line in enumerate(lines[i + 1:], start=i + 1):
                # A blank line stays in the block when the block goes on after it.
                if next_line == "" and k + 1 < len(lines) and lines[k + 1].startswith("    ") \
                        and not lines[k + 1].startswith("    $ "):
                    expected.append("")
                    continue
                if not next_line.startswith("    ") or next_line.startswith("    $ "):
                    break
                expected.append(next_line[4:])
            found.append((line[6:], expected))
    return found


def on_terminal(command, cwd, env):
    """What `command` prints on a terminal, and its exit status."""
    leader, follower = pty.openpty()
    process = subprocess.Popen(["bash", "--noprofile", "--norc", "-c", command], cwd=cwd, env=env,
                               stdin=subprocess.DEVNULL, stdout=follower, stderr=follower)
    os.close(follower)
    chunks = []
    while True:
        try:
            chunk = os.read(leader, 65536)
        except OSError:  # the terminal closes with the last process that had it
            break
        if not chunk:
            break
        chunks.append(chunk)
    os.close(leader)
    status = process.wait(timeout=600)
    text = b"".join(chunks).decode(errors="replace").replace("\r\n", "\n")
    return ANSI.sub("", text), status


def mask(line):
    line = TIME.sub("N s", line)
    return TIMING_FIELD.sub(r"\1 N", line)


def matches(expected, actual):
    """Line by line; '...' matches any lines, and times in seconds any time."""
    def same(a, b):
        return mask(a) == mask(b)

    def walk(e, a):
        if e == len(expected):
            return a == len(actual)
        if expected[e].strip() == "...":
            return any(walk(e + 1, k) for k in range(a, len(actual) + 1))
        return a < len(actual) and same(expected[e], actual[a]) and walk(e + 1, a + 1)

    while actual and actual[-1] == "":
        actual = actual[:-1]
    while expected and expected[-1] == "":
        expected = expected[:-1]
    return walk(0, 0)


def fresh_folder(folder, source):
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    for name in ["shaders", "tests"]:
        (folder / name).symlink_to(source / name)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True, type=Path)
    parser.add_argument("--cli", required=True, type=Path)
    parser.add_argument("--work", required=True, type=Path)
    args = parser.parse_args()
    source = args.source.resolve()
    env = dict(os.environ, CI="true", NO_COLOR="1", TERM="dumb",
               PATH=f"{args.cli.resolve().parent}:{os.environ['PATH']}")
    env.pop("GITHUB_ACTIONS", None)
    pages = [source / "README.md"] + sorted((source / "docs").glob("guide-*.md"))
    failures = []
    ran = 0
    for page in pages:
        folder = args.work.resolve() / page.stem
        fresh_folder(folder, source)
        last_status = 0
        for command, expected in examples(page):
            if command in SKIPPED:
                continue
            if expected is None:
                failures.append(f"{page.name}: '{command}' is neither run nor named in SKIPPED")
                continue
            key = (page.name, command)
            cwd = folder
            if key in FIXTURES:
                if FIXTURES[key] is lighted_cube_only:
                    cwd = folder / "lighted_cube"
                    cwd.mkdir(exist_ok=True)
                    FIXTURES[key](cwd, source)
                else:
                    FIXTURES[key](folder, source)
            if command == "echo $?":
                actual, status = f"{last_status}\n", 0
            else:
                actual, status = on_terminal(command, cwd, env)
                last_status = status
            ran += 1
            # A page whose output drifted by one character must not match.
            if expected and expected[0].strip() not in ("", "...") and \
                    matches([expected[0] + "x"] + expected[1:], actual.splitlines()):
                failures.append(f"{page.name}: '{command}' matches a changed output too")
            if not matches(expected, actual.splitlines()):
                failures.append(f"{page.name}: '{command}' printed\n{actual}"
                                f"where the page shows\n" + "\n".join(expected))
            if key in RESTORE_AFTER:
                fresh_folder(folder, source)
    for failure in failures:
        print("FAILED: " + failure + "\n", file=sys.stderr)
    print(f"{ran} commands of {len(pages)} pages run, {len(failures)} differing from the page; "
          f"not run: {', '.join(SKIPPED)}")
    return 1 if failures or ran == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
