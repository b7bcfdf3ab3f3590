#!/usr/bin/env python3
"""same_figures.py A.json B.json: whether two `shadecheck check --json` documents hold the same
figures. The timings (every `timing_ms`, the summary's `wall_seconds` and `timing_seconds`) are
left out, since they differ from run to run; everything else must be equal, number for number.
Prints the first differences and exits 1 when there are any."""
import json
import sys

TIMINGS = {"timing_ms"}
SUMMARY_TIMINGS = {"wall_seconds", "timing_seconds"}


def figures(path):
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    for key in SUMMARY_TIMINGS:
        doc.get("summary", {}).pop(key, None)
    return doc


def differences(a, b, where=""):
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted((set(a) | set(b)) - TIMINGS):
            if key not in a or key not in b:
                yield f"{where}.{key}: only in {'B' if key not in a else 'A'}"
            else:
                yield from differences(a[key], b[key], f"{where}.{key}")
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            yield f"{where}: {len(a)} items against {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            yield from differences(x, y, f"{where}[{i}]")
    elif a != b or type(a) is not type(b):
        yield f"{where}: {a!r} against {b!r}"


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: same_figures.py A.json B.json")
    found = list(differences(figures(sys.argv[1]), figures(sys.argv[2])))
    for line in found[:20]:
        print(line, file=sys.stderr)
    if found:
        print(f"{len(found)} figures differ between {sys.argv[1]} and {sys.argv[2]}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
