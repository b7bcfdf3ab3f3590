#!/usr/bin/env python3
"""Lint throughput and peak memory against glslangValidator, side by side.

Each pair runs, one after the other and in alternating order, `shadecheck lint DIR` (the default
--jobs, one worker per core), `shadecheck lint --jobs 1 DIR` and one `glslangValidator` over the
same files, and records the wall time and the peak resident memory of each (the largest of the
process and every process it waited for, from wait4). It prints the medians over the pairs and
the ratios of the medians.

    bench/make_lint_corpus.py /tmp/lint-corpus --count 2000
    bench/lint_bench.py /tmp/lint-corpus [--pairs 7] [--shadecheck build/bin/shadecheck]
"""
import argparse
import os
import pathlib
import statistics
import subprocess
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent


def measure(argv):
    start = time.perf_counter()
    with open(os.devnull, "wb") as null:
        proc = subprocess.Popen(argv, stdout=null, stderr=null)
        _, status, usage = os.wait4(proc.pid, 0)
    return time.perf_counter() - start, usage.ru_maxrss / 1024.0, os.waitstatus_to_exitcode(status)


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
