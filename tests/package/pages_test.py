#!/usr/bin/env python3
"""The man page and the bash and zsh completions name every command and option of the CLI.

The list of what must be there is read from the CLI's help (`shadecheck help`, `help COMMAND`),
which CLI11 prints from the definition that parses the command line. The man page must have a
section for each command and every option; the bash completion, run in bash, must offer each
command and each command's options; the zsh completion must parse and hold a spec of every
option in its command's case. Each check is also run on a page with one option taken out,
which it must refuse, so that a check that cannot fail does not pass.

    pages_test.py --cli build/bin/shadecheck --pages build/packaging
"""
import argparse
import gzip
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path


def run(*args, **kw):
    return subprocess.run(args, capture_output=True, text=True, **kw)


def help_commands(cli):
    text = run(cli, "help").stdout
    section = text.split("Subcommands:", 1)[1]
    commands = re.findall(r"^  (\S+)", section, re.M)
    return commands + ["help"]


def help_options(cli, command=None):
    text = run(cli, "help", command).stdout if command else run(cli, "--help").stdout
    section = text.split("Options:", 1)[1].split("Subcommands:", 1)[0]
    names = []
    for spec in re.findall(r"^  (-\S+)", section, re.M):
        names += spec.split(",")
    return names


def expected(cli):
    """{command: [option names]}, with '' for the program's own options."""
    table = {"": help_options(cli)}
    for command in help_commands(cli):
        table[command] = help_options(cli, command) if command != "help" else ["--man",
                                                                               "--completion"]
    return table


def man_sections(text):
    """{command: section text} of the man page's COMMANDS, and '' for OPTIONS."""
    plain = text.replace("\\-", "-")
    sections = {"": plain.split(".SH OPTIONS", 1)[1].split(".SH COMMANDS", 1)[0]}
    for block in plain.split(".SH COMMANDS", 1)[1].split(".SS ")[1:]:
        name, _, body = block.partition("\n")
        sections[name.strip()] = body.split(".SH ", 1)[0]
    return sections


def man_missing(table, page):
    sections = man_sections(page)
    missing = []
    for command, options in table.items():
        if command not in sections:
            missing.append(f"man: no section for '{command}'")
            continue
        for option in options:
            if not re.search(r"\\fB" + re.escape(option) + r"\\fR", sections[command]):
                missing.append(f"man: '{command}' lacks {option}")
    return missing


def bash_offers(script, words):
    """What the completion offers for the command line `words` (the last one being completed)."""
    quoted = " ".join("'" + w + "'" for w in words)
    program = (f"source '{script}'\nCOMP_WORDS=({quoted})\nCOMP_CWORD={len(words) - 1}\n"
               "_shadecheck\nprintf '%s\\n' \"${COMPREPLY[@]}\"\n")
    result = run("bash", "--norc", "--noprofile", "-c", program, cwd=tempfile.gettempdir())
    return set(result.stdout.split())


def bash_missing(table, script):
    missing = []
    top = bash_offers(script, ["shadecheck", ""])
    for command in table:
        if command and command not in top:
            missing.append(f"bash: does not offer the command '{command}'")
    for option in table[""]:
        if option not in bash_offers(script, ["shadecheck", "-"]):
            missing.append(f"bash: does not offer {option}")
    for command, options in table.items():
        if not command:
            continue
        offered = bash_offers(script, ["shadecheck", command, "-"])
        for option in options:
            if option not in offered:
                missing.append(f"bash: '{command}' does not offer {option}")
    return missing


def zsh_missing(table, script):
    missing = []
    if shutil.which("zsh") is None:
        return ["zsh: not installed (scripts/setup.sh installs it)"]
    parsed = run("zsh", "-n", str(script))
    if parsed.returncode != 0:
        missing.append(f"zsh: the script does not parse: {parsed.stderr.strip()}")
    text = Path(script).read_text()
    top = text.split("  case $command in", 1)
    blocks = {"": top[0]}
    for block in top[1].split("\n    (")[1:]:
        name, _, body = block.partition(")")
        blocks[name] = body
    for command, options in table.items():
        if command not in blocks:
            missing.append(f"zsh: no case for '{command}'")
            continue
        if command and f"'{command}:" not in top[0]:
            missing.append(f"zsh: the command '{command}' is not described")
        for option in options:
            if not re.search(r"'(\*|\([^)]*\))?" + re.escape(option) + r"\[", blocks[command]):
                missing.append(f"zsh: '{command}' lacks {option}")
    return missing


def without(text, option):
    """The page with every mention of `option` taken out, as a page that drifted would be."""
    return text.replace(option, "")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", required=True)
    parser.add_argument("--pages", required=True, type=Path)
    args = parser.parse_args()
    args.pages = args.pages.resolve()
    table = expected(args.cli)
    failures = []
    if len(table) < 12 or len(table["lint"]) < 10:
        failures.append(f"the CLI's help lists too little to check: {table}")

    man = gzip.decompress((args.pages / "shadecheck.1.gz").read_bytes()).decode()
    failures += man_missing(table, man)
    bash = args.pages / "shadecheck.bash"
    failures += bash_missing(table, bash)
    zsh = args.pages / "_shadecheck"
    failures += zsh_missing(table, zsh)

    # The same checks must refuse a page that lacks one option of lint.
    with tempfile.TemporaryDirectory() as scratch:
        drifted_bash = Path(scratch) / "shadecheck.bash"
        drifted_bash.write_text(without(bash.read_text(), "--link"))
        drifted_zsh = Path(scratch) / "_shadecheck"
        drifted_zsh.write_text(without(zsh.read_text(), "--link"))
        for name, found in [("man", man_missing(table, without(man.replace("\\-", "-"), "--link"))),
                            ("bash", bash_missing(table, drifted_bash)),
                            ("zsh", zsh_missing(table, drifted_zsh))]:
            if not any("--link" in f for f in found):
                failures.append(f"{name}: a page without lint's --link was not refused")

    for f in failures:
        print(f, file=sys.stderr)
    counted = sum(len(v) for v in table.values())
    print(f"{len(table) - 1} commands, {counted} options: "
          f"{'every one' if not failures else 'not every one'} in the man page and completions")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
