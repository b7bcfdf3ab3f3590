#!/usr/bin/env python3
"""Lint throughput and peak memory against glslangValidator, side by side.

Each pair runs, one after the other and in alternating order, `shadecheck lint DIR` (the default
--jobs, one worker per core), `shadecheck lint --jobs 1 DIR` and one `glslangValidator` over the
same files, and records the wall time and the peak resident memory of each (the largest of the
process and every process it waited for, from GNU time). It prints the medians over the pairs and
the ratios of the medians.

    bench/make_lint_corpus.py /tmp/lint-corpus --count 2000
    bench/lint_bench.py /tmp/lint-corpus [--pairs 7] [--shadecheck build/bin/shadecheck]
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
    with tempfile.NamedTemporaryFile(mode="r") as peak, open(os.devnull, "wb") as null:
        start = time.perf_counter()
        code = subprocess.call(["/usr/bin/time", "-f", "%M", "-o", peak.name] + argv, stdout=null, stderr=null)
        wall = time.perf_counter() - start
        kib = int(peak.read().split()[-1])
    return wall, kib / 1024.0, code


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("corpus")
    parser.add_argument("--pairs", type=int, default=7)
    parser.add_argument("--shadecheck", default=str(ROOT / "build" / "bin" / "shadecheck"))
    parser.add_argument("--glslang", default="glslangValidator")
    args = parser.parse_args()
    files = sorted(str(p) for p in pathlib.Path(args.corpus).iterdir() if p.suffix in (".vert", ".frag"))
    runs = {
        "shadecheck lint (default jobs)": [args.shadecheck, "lint", args.corpus],
        "shadecheck lint --jobs 1": [args.shadecheck, "lint", "--jobs", "1", args.corpus],
        "glslangValidator": [args.glslang] + files,
    }
    results = {name: [] for name in runs}
    for pair in range(args.pairs):
        order = list(runs) if pair % 2 == 0 else list(reversed(runs))
        for name in order:
            results[name].append(measure(runs[name]))
    print("%d files, %d pairs, %d cores" % (len(files), args.pairs, len(os.sched_getaffinity(0))))
    base_time = statistics.median(r[0] for r in results["glslangValidator"])
    base_mem = statistics.median(r[1] for r in results["glslangValidator"])
    for name, rows in results.items():
        wall = statistics.median(r[0] for r in rows)
        peak = statistics.median(r[1] for r in rows)
        codes = sorted(set(r[2] for r in rows))
        print("%-32s median %.3f s (%.2fx glslangValidator's time)  peak %.1f MB (%.2fx)  exit %s"
              % (name, wall, wall / base_time, peak, peak / base_mem, codes))


if __name__ == "__main__":
    main()
