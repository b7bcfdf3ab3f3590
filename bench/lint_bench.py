#!/usr/bin/env python3
"""Lint throughput and peak memory against glslangValidator, side by side.

Each pair runs, one after the other and in alternating order, `shadecheck lint DIR` (the default
--jobs, one worker per core), `shadecheck lint --jobs 1 DIR` and one `glslangValidator` over the
same files, and records the wall time, the CPU time (user and system, of the process and every
process it waited for) and the peak resident memory of each (the largest of the process and every
process it waited for), from GNU time. It prints the medians over the pairs, the ratios of the
medians and the load average before and after, since on a shared machine the wall times follow
the load.

    bench/make_lint_corpus.py /tmp/lint-corpus --count 2000
    bench/lint_bench.py /tmp/lint-corpus [--pairs 7] [--shadecheck build/bin/shadecheck]
        [--before OTHER_BUILD/bin/shadecheck] [--minimal]

With --before, a second shadecheck build is measured in the same pairs, for a before-and-after
comparison under the same load. With --minimal it then does the same over as many copies of a
two-line fragment shader: what that costs a file is what every parse pays whatever the shader.
"""
import argparse
import os
import pathlib
import statistics
import subprocess
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent


def measure(argv):
    # GNU time reports the peak of the process it runs and of every process that one waited
    # for; taken here from wait4 instead, it would include this Python process's own pages,
    # which a forked child keeps in its count until it execs.
    with tempfile.NamedTemporaryFile(mode="r") as report, open(os.devnull, "wb") as null:
        start = time.perf_counter()
        code = subprocess.call(["/usr/bin/time", "-f", "%M %U %S", "-o", report.name] + argv, stdout=null, stderr=null)
        wall = time.perf_counter() - start
        kib, user, system = report.read().split()[-3:]
    return wall, int(kib) / 1024.0, float(user) + float(system), code


MINIMAL_SHADER = "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n"


def bench(corpus, args):
    files = sorted(str(p) for p in pathlib.Path(corpus).iterdir() if p.suffix in (".vert", ".frag"))
    runs = {
        "shadecheck lint (default jobs)": [args.shadecheck, "lint", corpus],
        "shadecheck lint --jobs 1": [args.shadecheck, "lint", "--jobs", "1", corpus],
        "glslangValidator": [args.glslang] + files,
    }
    if args.before:
        runs["before: lint (default jobs)"] = [args.before, "lint", corpus]
        runs["before: lint --jobs 1"] = [args.before, "lint", "--jobs", "1", corpus]
    results = {name: [] for name in runs}
    load_before = os.getloadavg()
    for pair in range(args.pairs):
        order = list(runs) if pair % 2 == 0 else list(reversed(runs))
        for name in order:
            results[name].append(measure(runs[name]))
    load_after = os.getloadavg()
    print("%s: %d files, %d pairs, %d cores, load average %.2f %.2f %.2f before, %.2f %.2f %.2f after"
          % ((corpus, len(files), args.pairs, len(os.sched_getaffinity(0))) + load_before + load_after))
    base = [statistics.median(r[i] for r in results["glslangValidator"]) for i in range(3)]
    for name, rows in results.items():
        wall, peak, cpu = (statistics.median(r[i] for r in rows) for i in range(3))
        codes = sorted(set(r[3] for r in rows))
        print("%-32s median %.3f s (%.2fx glslangValidator's time)  CPU %.2f s (%.2fx, %.0f us a file)  peak %.1f MB (%.2fx)  exit %s"
              % (name, wall, wall / base[0], cpu, cpu / base[2], cpu / len(files) * 1e6, peak, peak / base[1], codes))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("corpus")
    parser.add_argument("--pairs", type=int, default=7)
    parser.add_argument("--shadecheck", default=str(ROOT / "build" / "bin" / "shadecheck"))
    parser.add_argument("--glslang", default="glslangValidator")
    parser.add_argument("--before", help="another shadecheck build, measured in the same pairs")
    parser.add_argument("--minimal", action="store_true",
                        help="also over as many copies of a two-line fragment shader")
    args = parser.parse_args()
    bench(args.corpus, args)
    if args.minimal:
        count = sum(1 for p in pathlib.Path(args.corpus).iterdir() if p.suffix in (".vert", ".frag"))
        with tempfile.TemporaryDirectory() as minimal:
            for i in range(count):
                pathlib.Path(minimal, "m%05d.frag" % i).write_text(MINIMAL_SHADER)
            bench(minimal, args)


if __name__ == "__main__":
    main()
