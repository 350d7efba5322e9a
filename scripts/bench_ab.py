#!/usr/bin/env python3
"""Compare bench_step builds on a noisy machine: interleaved, order alternating.

    scripts/bench_ab.py --filter '^BM_Chain/(10|100|1000)/0$' --rounds 6 \
        before=/tmp/bench_step.old after=build/benchmarks/bench_step

Each round runs every build once (the order reversed on odd rounds, so that
neither build always gets the quieter slot), with --benchmark_repetitions
samples per benchmark. Prints, per benchmark and build, the minimum and the
median CPU time over all samples, and the ratio of each build's minimum to
the first build's. On this project's shared 2-core machine medians ran
30-45% above minima (docs/performance.md): compare minima from one run.
"""
import argparse
import json
import statistics
import subprocess


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--filter", required=True, help="--benchmark_filter regex")
    parser.add_argument("--rounds", type=int, default=6)
    parser.add_argument("--repetitions", type=int, default=4)
    parser.add_argument("--min-time", default="0.2", help="--benchmark_min_time (s)")
    parser.add_argument("builds", nargs="+", help="label=path/to/bench_step")
    args = parser.parse_args()
    builds = [b.split("=", 1) for b in args.builds]
    samples = {}  # (benchmark, label) -> CPU times
    units = {}
    for r in range(args.rounds):
        for label, binary in builds if r % 2 == 0 else builds[::-1]:
            out = subprocess.run(
                [binary, "--benchmark_filter=" + args.filter, "--benchmark_format=json",
                 "--benchmark_min_time=" + args.min_time,
                 "--benchmark_repetitions=%d" % args.repetitions],
                capture_output=True, text=True, check=True).stdout
            for bm in json.loads(out)["benchmarks"]:
                if bm.get("run_type") == "aggregate":
                    continue
                name = bm["run_name"]
                samples.setdefault((name, label), []).append(bm["cpu_time"])
                units[name] = bm["time_unit"]
    names = sorted({n for n, _ in samples})
    first = builds[0][0]
    for name in names:
        base = min(samples.get((name, first), [float("nan")]))
        for label, _ in builds:
            v = samples.get((name, label))
            if not v:
                continue
            print("%-40s %-8s min %10.4g %s  median %10.4g  x%.3f  (%d samples)" %
                  (name, label, min(v), units[name], statistics.median(v), min(v) / base, len(v)))


if __name__ == "__main__":
    main()
