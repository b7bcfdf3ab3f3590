#!/usr/bin/env python3
"""The Debian package: built by cpack, well formed, and working from where it is unpacked.

Builds shadecheck_<version>_amd64.deb with `cpack -G DEB` from the build folder into a scratch
folder, then checks

- its control fields (name, the project's version, amd64) and that its Depends are run-time
  packages (dpkg-shlibdeps' and Mesa's), no -dev package;
- that it holds the CLI, the man page, the completions, the CMake package with its version
  file, the docs and the copyright file, and none of the static libraries;
- that lintian finds no error in it, and that docs/install.md answers every warning it gives;
- that the CLI unpacked into a scratch root (dpkg-deb -x) prints the version, and lints and
  checks the chapter's shaders from there.

    deb_test.py --build build --source . --version 0.1.0 --work build/tests/package/deb
"""
import argparse
import re
import shutil
import subprocess
import sys
from pathlib import Path

failures = []


def run(*args, **kw):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, **kw)


def expect(condition, what):
    if not condition:
        failures.append(what)
    return condition


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", required=True, type=Path)
    parser.add_argument("--source", required=True, type=Path)
    parser.add_argument("--version", required=True)
    parser.add_argument("--work", required=True, type=Path)
    args = parser.parse_args()
    work = args.work.resolve()
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)

    made = run("cpack", "-G", "DEB", "--config", args.build.resolve() / "CPackConfig.cmake",
               "-B", work)
    deb = work / f"shadecheck_{args.version}_amd64.deb"
    if not expect(made.returncode == 0 and deb.exists(),
                  f"cpack did not make {deb.name} ({made.returncode}):\n{made.stdout}{made.stderr}"):
        return report()

    fields = {f: run("dpkg-deb", "-f", deb, f).stdout.strip()
              for f in ["Package", "Version", "Architecture", "Depends", "Installed-Size"]}
    expect(fields["Package"] == "shadecheck", f"Package: {fields['Package']}")
    expect(fields["Version"] == args.version,
           f"Version: {fields['Version']}, not the project's {args.version}")
    expect(fields["Architecture"] == "amd64", f"Architecture: {fields['Architecture']}")
    depends = [d.strip().split(" ")[0] for d in fields["Depends"].split(",") if d.strip()]
    expect(not [d for d in depends if d.endswith("-dev")], f"Depends names -dev packages: {depends}")
    for needed in ["libc6", "libstdc++6", "libosmesa6", "libegl1"]:
        expect(needed in depends, f"Depends lacks {needed}: {depends}")

    contents = run("dpkg-deb", "--contents", deb).stdout
    paths = {line.split()[-1].lstrip(".") for line in contents.splitlines() if line.split()}
    for wanted in ["/usr/bin/shadecheck", "/usr/share/man/man1/shadecheck.1.gz",
                   "/usr/share/bash-completion/completions/shadecheck",
                   "/usr/share/zsh/vendor-completions/_shadecheck",
                   "/usr/lib/cmake/shadecheck/shadecheckConfig.cmake",
                   "/usr/lib/cmake/shadecheck/shadecheckConfigVersion.cmake",
                   "/usr/lib/cmake/shadecheck/ShadecheckShaderCheck.cmake",
                   "/usr/share/doc/shadecheck/copyright", "/usr/share/doc/shadecheck/changelog.gz",
                   "/usr/share/doc/shadecheck/CHANGES.md", "/usr/share/doc/shadecheck/docs/ci.md"]:
        expect(wanted in paths, f"the package lacks {wanted}")
    expect(not [p for p in paths if p.endswith(".a") or p.startswith("/usr/include")],
           "the package holds static libraries or headers")

    # lintian: no error; every warning it gives is answered, by its tag, in docs/install.md.
    lint = run("lintian", "--tag-display-limit", "0", deb)
    tags = re.findall(r"^([EW]): shadecheck[^:]*: (\S+)", lint.stdout, re.M)
    expect(lint.returncode == 0 and not [t for s, t in tags if s == "E"],
           f"lintian reports errors ({lint.returncode}):\n{lint.stdout}{lint.stderr}")
    answered = (args.source / "docs" / "install.md").read_text()
    for tag in sorted({t for s, t in tags if s == "W"}):
        expect(f"`{tag}`" in answered, f"docs/install.md does not answer lintian's warning {tag}")

    # The CLI from the unpacked package, on the chapter's shaders.
    root = work / "root"
    expect(run("dpkg-deb", "-x", deb, root).returncode == 0, "dpkg-deb -x failed")
    cli = root / "usr" / "bin" / "shadecheck"
    shaders = (args.source / "shaders").resolve()
    version = run(cli, "--version")
    expect(version.returncode == 0 and version.stdout.startswith(f"shadecheck {args.version}\n"),
           f"--version from the package: {version.returncode} {version.stdout}{version.stderr}")
    config_version = (root / "usr/lib/cmake/shadecheck/shadecheckConfigVersion.cmake").read_text()
    expect(f'set(PACKAGE_VERSION "{args.version}")' in config_version,
           "the CMake package's version file does not give the project's version")
    chapter = sorted(str(p) for p in shaders.iterdir() if p.suffix in (".vert", ".frag"))
    lint_run = run(cli, "lint", "--link", *chapter, cwd=work)
    expect(lint_run.returncode == 0 and
           f"{len(chapter)} files checked: 0 errors, 0 warnings" in lint_run.stderr,
           f"lint from the package: {lint_run.returncode}\n{lint_run.stderr}")
    # The listing the book prints wrongly must fail there too.
    errata = run(cli, "lint", shaders / "errata", cwd=work)
    expect(errata.returncode == 1 and "error: 'lightDirection': undeclared identifier" in errata.stderr,
           f"lint of shaders/errata from the package: {errata.returncode}\n{errata.stderr}")
    check_run = run(cli, "check", shaders, "--backend", "llvmpipe", "--jobs", "2", cwd=work)
    expect(check_run.returncode == 0 and re.search(r"^9 runs: 9 passed, 0 failed",
                                                   check_run.stdout + check_run.stderr, re.M),
           f"check from the package: {check_run.returncode}\n{check_run.stdout}{check_run.stderr}")
    print(f"{deb.name}: {fields['Installed-Size']} KiB installed; Depends: {fields['Depends']}")
    print(lint.stdout, end="")
    return report()


def report():
    for f in failures:
        print("FAILED: " + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
