#!/usr/bin/env python3
"""How often does `shadecheck check` fail a correct program? Every pair bench/make_program_set.py
makes is a correct program in a valid scene, so every verdict but `pass` is a false failure, and
a pass with a `suspicious` fidelity finding (check/fidelity.h) a false suspicion.

For each seed the set is made in batches in a temporary directory (one batch on disk at a time,
so that a large run needs little space and a batch whose check dies loses only its own runs),
and each batch is checked once per backend with `check DIR --backend B --jobs J --json F`. It
prints, per seed and backend, the programs run, each false failure (name, verdict, the first
line of its reason), the rate, the check's wall time, programs per minute and the figures the
JSON gives per run (pixels compared, coverage mismatches, depth-order ties, and the mean of each
numeric field whose name holds "undecided", where the JSON has one), and writes the same to
--out. Exit status: 0 when no run failed or was flagged, 1 when one was or a batch gave no
results, 2 for a bad argument.

    bench/false_failures.py [--cli build/bin/shadecheck] [--count 1000] [--seeds 1,2,3]
                            [--backend llvmpipe|softpipe|all] [--jobs 2] [--batch 500]
                            [--out summary.json]
"""
import argparse
import json
import os
import pathlib
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
BACKENDS = {"llvmpipe": ["llvmpipe"], "softpipe": ["softpipe"], "all": ["llvmpipe", "softpipe"]}


def load():
    return [round(v, 2) for v in os.getloadavg()]


def cpu_model():
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def seeds_list(text):
    try:
        seeds = [int(s) for s in text.split(",") if s.strip() != ""]
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a comma-separated list of integers: {text!r}")
    if not seeds:
        raise argparse.ArgumentTypeError("no seed given")
    return seeds


def positive(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}")
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def undecided_fields(run, prefix=""):
    """The numeric fields of one run's JSON, tables included, whose name holds "undecided"."""
    found = {}
    for key, value in run.items():
        path = prefix + key
        if isinstance(value, dict):
            found.update(undecided_fields(value, path + "."))
        elif "undecided" in key and isinstance(value, (int, float)) and not isinstance(value, bool):
            found[path] = value
    return found


def pair_index(program):
    m = re.search(r"_v([0-9]+)$", program)
    return int(m.group(1)) if m else None


class Tally:
    """One seed on one backend, summed over its batches."""

    def __init__(self, seed, backend, count):
        self.seed, self.backend, self.count = seed, backend, count
        self.runs, self.wall, self.failures, self.batch_errors = 0, 0.0, [], []
        self.pixels, self.coverage, self.ties = [], 0, 0
        self.undecided = {}
        self.suspicions = []  # runs that pass with a `suspicious` fidelity finding

    def add(self, results):
        for r in results:
            self.runs += 1
            self.pixels.append(r.get("pixels_compared", 0))
            self.coverage += r.get("coverage_mismatches", 0)
            self.ties += r.get("depth_order_ties", 0)
            for path, value in undecided_fields(r).items():
                self.undecided.setdefault(path, []).append(value)
            if r.get("verdict") == "pass" and r.get("suspicious"):
                finding = r["suspicious"]
                self.suspicions.append({"program": r.get("program"), "index": pair_index(r.get("program", "")),
                                        "finding": finding if isinstance(finding, (str, int, float)) else
                                        json.dumps(finding)[:300]})
            if r.get("verdict") != "pass":
                reason = (r.get("reason") or "").strip().splitlines()
                self.failures.append({"program": r.get("program"), "index": pair_index(r.get("program", "")),
                                      "verdict": r.get("verdict"), "reason": reason[0] if reason else "",
                                      "pixels_out_of_tolerance": r.get("pixels_out_of_tolerance"),
                                      "coverage_mismatches": r.get("coverage_mismatches")})

    def summary(self):
        minutes = self.wall / 60.0
        return {"seed": self.seed, "backend": self.backend, "programs": self.count, "runs": self.runs,
                "false_failures": len(self.failures), "false_suspicions": len(self.suspicions),
                "rate": len(self.failures) / self.runs if self.runs else None,
                "wall_seconds": round(self.wall, 3),
                "programs_per_minute": round(self.runs / minutes, 1) if minutes > 0 else None,
                "pixels_compared_mean": round(statistics.mean(self.pixels), 1) if self.pixels else None,
                "coverage_mismatches_total": self.coverage, "depth_order_ties_total": self.ties,
                "undecided_means": {k: statistics.mean(v) for k, v in sorted(self.undecided.items())},
                "failures": self.failures, "suspicions": self.suspicions, "batch_errors": self.batch_errors}


def check_batch(args, programs, backend, json_path):
    """The batch's results on `backend` (None when there are none), the check's wall time, and
    what went wrong, if anything: an exit status other than 0 or 1, or no JSON."""
    json_path.unlink(missing_ok=True)  # a dead check must not leave the last batch's results to be read
    start = time.monotonic()
    run = subprocess.run([args.cli, "check", str(programs), "--backend", backend, "--jobs", str(args.jobs),
                          "--json", str(json_path)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    elapsed = time.monotonic() - start
    error = None if run.returncode in (0, 1) else f"check exited {run.returncode}" + (
        f": {run.stderr.strip()[-500:]}" if run.stderr.strip() else "")
    try:
        return json.loads(json_path.read_text())["results"], elapsed, error
    except (OSError, ValueError, KeyError) as e:
        return None, elapsed, error or f"no results in {json_path.name}: {e}"


def run_seed(args, seed, tmp):
    """The seed's summaries, one per backend, and the seconds spent making its pairs."""
    tallies = {b: Tally(seed, b, args.count) for b in BACKENDS[args.backend]}
    making = 0.0
    for first in range(0, args.count, args.batch):
        size = min(args.batch, args.count - first)
        programs = tmp / f"seed{seed}-{first}"
        start = time.monotonic()
        subprocess.run([sys.executable, str(HERE / "make_program_set.py"), str(programs), "--count", str(size),
                        "--first", str(first), "--seed", str(seed), "--shaders", str(args.shaders)],
                       check=True, stdout=subprocess.DEVNULL)
        making += time.monotonic() - start
        for backend, tally in tallies.items():
            results, elapsed, error = check_batch(args, programs, backend, tmp / "results.json")
            tally.wall += elapsed
            if error is None and len(results or []) != size:
                error = f"{len(results or [])} results for {size} programs"
            if error is not None:
                tally.batch_errors.append({"first": first, "count": size, "error": error})
                print(f"  seed {seed} {backend}: pairs {first}..{first + size - 1}: {error}", flush=True)
            tally.add(results or [])
            print(f"  seed {seed} {backend}: pairs {first}..{first + size - 1}: {elapsed:.1f} s, "
                  f"false failures so far: {len(tally.failures)} (load {load()[0]})", flush=True)
        shutil.rmtree(programs)
    return [t.summary() for t in tallies.values()], making


def print_summary(s):
    rate = f"{100 * s['rate']:.2f} %" if s["rate"] is not None else "-"
    print(f"seed {s['seed']}, {s['backend']}: {s['runs']} of {s['programs']} programs run, "
          f"{s['false_failures']} false failures ({rate}), {s['false_suspicions']} flagged suspicious, "
          f"{s['wall_seconds']:.1f} s, {s['programs_per_minute']} programs a minute")
    print(f"  pixels compared per run (mean) {s['pixels_compared_mean']}, coverage mismatches "
          f"{s['coverage_mismatches_total']}, depth-order ties {s['depth_order_ties_total']}")
    for path, mean in s["undecided_means"].items():
        print(f"  {path} per run (mean) {mean:.3f}")
    for f in s["failures"]:
        print(f"  FALSE FAILURE {f['program']} ({f['verdict']}): {f['reason']}")
        if f["index"] is not None:
            print(f"    remake it: bench/make_program_set.py DIR --seed {s['seed']} --first {f['index']} --count 1")
    for f in s["suspicions"]:
        print(f"  FLAGGED SUSPICIOUS {f['program']}: {f['finding']}")
    for e in s["batch_errors"]:
        print(f"  BATCH ERROR pairs {e['first']}..{e['first'] + e['count'] - 1}: {e['error']}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", default="build/bin/shadecheck", help="the shadecheck to run")
    parser.add_argument("--count", type=positive, default=1000, help="pairs per seed (default 1000)")
    parser.add_argument("--seeds", type=seeds_list, default=[1], help="comma-separated seeds (default 1)")
    parser.add_argument("--backend", choices=sorted(BACKENDS), default="all")
    parser.add_argument("--jobs", type=int, default=2, help="check --jobs (default 2; 0: one per core)")
    parser.add_argument("--batch", type=positive, default=500, help="pairs per check invocation (default 500)")
    parser.add_argument("--shaders", type=pathlib.Path, default=HERE.parent / "shaders",
                        help="the chapter's programs the set is made from (default shaders/)")
    parser.add_argument("--out", type=pathlib.Path, help="write the summary as JSON to this file")
    args = parser.parse_args()
    if args.jobs < 0:
        parser.error(f"--jobs must not be negative, got {args.jobs}")
    cli = shutil.which(args.cli) or (args.cli if os.access(args.cli, os.X_OK) else None)
    if cli is None or not pathlib.Path(cli).is_file():
        parser.error(f"--cli {args.cli}: not an executable file")
    args.cli = str(pathlib.Path(cli).resolve())
    if args.out is not None and not args.out.resolve().parent.is_dir():
        parser.error(f"--out {args.out}: no such folder")
    if not list(args.shaders.glob("*.scene.toml")):
        parser.error(f"--shaders {args.shaders}: no *.scene.toml")

    machine = {"cpu": cpu_model(), "cores": os.cpu_count(), "system": platform.platform()}
    print(f"false_failures: {args.count} pairs a seed, seeds {','.join(map(str, args.seeds))}, "
          f"backend {args.backend}, --jobs {args.jobs}, batches of {args.batch}")
    print(f"  {machine['cpu']}, {machine['cores']} cores, load before: {load()}", flush=True)
    load_before, summaries, making, start = load(), [], 0.0, time.monotonic()
    with tempfile.TemporaryDirectory(prefix="shadecheck-false-failures-") as tmp:
        for seed in args.seeds:
            seed_summaries, seed_making = run_seed(args, seed, pathlib.Path(tmp))
            summaries += seed_summaries
            making += seed_making
    wall = time.monotonic() - start
    print()
    for s in summaries:
        print_summary(s)
    runs = sum(s["runs"] for s in summaries)
    failures = sum(s["false_failures"] for s in summaries)
    suspicions = sum(s["false_suspicions"] for s in summaries)
    errors = sum(len(s["batch_errors"]) for s in summaries)
    status = 0 if failures == 0 and suspicions == 0 and errors == 0 else 1
    print(f"in all: {runs} runs, {failures} false failures, {suspicions} flagged suspicious, "
          f"{errors} batch errors, {wall:.1f} s "
          f"({making:.1f} s of it making the pairs; load after: {load()})")
    if args.out:
        args.out.write_text(json.dumps({
            "command": sys.argv, "cli": args.cli, "count": args.count, "seeds": args.seeds,
            "backends": BACKENDS[args.backend], "jobs": args.jobs, "batch": args.batch, "machine": machine,
            "load_before": load_before, "load_after": load(), "wall_seconds": round(wall, 3),
            "making_seconds": round(making, 3),
            "runs": runs, "false_failures": failures, "false_suspicions": suspicions,
            "batch_errors": errors, "exit_status": status,
            "results": summaries}, indent=2) + "\n")
    return status


if __name__ == "__main__":
    sys.exit(main())
