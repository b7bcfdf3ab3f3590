#!/usr/bin/env python3
"""Writes a corpus of distinct GLSL ES 1.00 shaders for the lint benchmark.

The shaders are the project's own: the chapter's programs under shaders/ and the lint cases
under tests/lint_cases/, each written again in COUNT / (number of bases) variants that rename
the identifiers the shader declares, change its numeric constants and add helper functions, so
that no two files are the same text. Nothing is taken from other projects.

    bench/make_lint_corpus.py OUT_DIR [--count N] [--seed S]
"""
import argparse
import pathlib
import random
import re

ROOT = pathlib.Path(__file__).resolve().parent.parent
DECLARED = re.compile(r"\b(?:uniform|attribute|varying)\s+(?:(?:lowp|mediump|highp)\s+)?\w+\s+(\w+)")
NUMBER = re.compile(r"(?<![\w.])(\d+\.\d+)(?![\w.])")


def bases():
    found = []
    for folder in (ROOT / "shaders", ROOT / "tests" / "lint_cases"):
        for path in sorted(folder.rglob("*")):
            # Left out: the shaders that crash glslang or that shadecheck refuses for their macro
            # expansion, which glslangValidator would spend its memory on.
            hostile = path.name.startswith("front-end-crash") or (
                path.name.startswith("macro-") and ".bad." in path.name and "length" not in path.name)
            if path.suffix in (".vert", ".frag") and path.stat().st_size < 64 * 1024 and not hostile:
                found.append(path)
    return found


def variant(text, index, rng):
    for name in sorted(set(DECLARED.findall(text)), key=len, reverse=True):
        text = re.sub(r"\b%s\b" % re.escape(name), "%s_v%d" % (name, index), text)
    text = NUMBER.sub(lambda m: "%.4f" % (float(m.group(1)) * rng.uniform(0.5, 1.5)), text)
    helpers = "".join(
        "float helper_%d_%d(float x) { return x * %.3f + %.3f; }\n" % (index, k, rng.random(), rng.random())
        for k in range(rng.randint(0, 4)))
    # After the first line, so that a #version stays first.
    first, _, rest = text.partition("\n")
    if first.startswith("#version") or first.startswith("#extension"):
        return first + "\n" + helpers + rest
    return helpers + text


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir")
    parser.add_argument("--count", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    out = pathlib.Path(args.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rng = random.Random(args.seed)
    sources = bases()
    for i in range(args.count):
        base = sources[i % len(sources)]
        text = base.read_text(encoding="utf-8", errors="replace")
        (out / ("%05d_%s" % (i, base.name))).write_text(variant(text, i, rng), encoding="utf-8")
    print("%d shaders from %d bases in %s" % (args.count, len(sources), out))


if __name__ == "__main__":
    main()
