#!/usr/bin/env python3
"""Instruction counts behind docs/accuracy-cost.md's cost table.

For each study folder given (docs/accuracy-cost/<name>/, written by
scripts/accuracy_cost_studies.sh) and each target error, the exact runs
(energy and constraints at round-off) that reach the target, the cheapest
few by the study's stepping time and by its Newton count, and CVODE Adams'
cheapest runs reaching it, are rerun with `multibody-sim run` under
callgrind, counting the instructions inside the outermost
IntervalStepper::advance() (the stepping, as the study times it). Wall
times on the shared machine are noisy; instruction counts repeat.

  scripts/accuracy_cost_instructions.py bowl S2_double_pendulum ...
  options: --targets 1e-5,1e-8 --per-target 3 --sim PATH
Prints one markdown table per folder (and the raw counts as CSV to stderr).
"""
import argparse
import csv
import os
import re
import subprocess
import sys

EXACT_DE = 1e-12  # max |dE| relative to the energy scale (round-off of the longest runs)
EXACT_G = 1e-13  # max |g| (m)


def summary_header(folder):
    with open(os.path.join(folder, "study_summary.txt")) as f:
        first = f.readline()
    m = re.match(r"study of (\S+) \((\S+)\): duration (\S+) s, trajectory sampled every (\S+) s", first)
    if not m:
        sys.exit(f"{folder}/study_summary.txt: unexpected first line: {first.strip()}")
    return m.group(1), float(m.group(3)), m.group(4)


def run_args(model, duration, sample, row):
    scheme = row["scheme"]
    a = [model, "--duration", repr(duration)]
    if scheme.startswith("endpoint"):
        a += ["--scheme", "endpoint"]
        a += ["--formulation", "reduced" if scheme.endswith("-reduced") else "augmented"]
        base = scheme.removesuffix("-reduced")
        if base.startswith("endpoint-o"):
            a += ["--order", base.removeprefix("endpoint-o")]
        if base == "endpoint-adaptive":
            a += ["--adaptive", "--rtol", row["rtol"], "--dt", sample]
        else:
            a += ["--dt", row["dt"]]
    elif scheme in ("cvode", "cvode-bdf"):
        a += ["--scheme", "cvode", "--cvode-method", "bdf" if scheme == "cvode-bdf" else "adams"]
        a += ["--rtol", row["rtol"], "--atol", repr(float(row["rtol"]) / 100.0), "--dt", sample]
    else:
        raise ValueError(scheme)
    return a


def label(row):
    s = row["scheme"].replace("endpoint-", "").replace("endpoint", "o2")
    s = s.replace("-reduced", " reduced")
    if row["rtol"]:
        return f"{s}, rtol {row['rtol']}"
    return f"{s}, dt {row['dt']}"


def count(sim, args, cache):
    key = tuple(args)
    if key not in cache:
        cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null",
               "--toggle-collect=hamilton::IntervalStepper::advance*", sim, "--log-level", "warn",
               "run"] + args
        out = subprocess.run(cmd, capture_output=True, text=True)
        m = re.search(r"Collected : (\d+)", out.stderr)
        if not m:
            sys.exit("callgrind gave no count for: " + " ".join(cmd) + "\n" + out.stderr[-2000:])
        cache[key] = int(m.group(1))
        print(f"{int(m.group(1))},{' '.join(args)}", file=sys.stderr, flush=True)
    return cache[key]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("folders", nargs="+")
    p.add_argument("--targets", default="1e-5,1e-8")
    p.add_argument("--per-target", type=int, default=3)
    p.add_argument("--sim", default=os.environ.get("MULTIBODY_SIM",
                                                   "build/apps/multibody-sim/multibody-sim"))
    a = p.parse_args()
    targets = [float(t) for t in a.targets.split(",")]
    cache = {}
    for name in a.folders:
        folder = name if os.path.isdir(name) else os.path.join("docs/accuracy-cost", name)
        model, duration, sample = summary_header(folder)
        with open(os.path.join(folder, "study.csv")) as f:
            rows = [r for r in csv.DictReader(f) if r["completed"] == "true"]
        print(f"\n{name} ({model}, {duration:g} s, sampled every {sample} s)\n")
        print("| target | run | error | Newton | instructions | CVODE Adams | error | instructions | ratio |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
        for t in targets:
            reach = [r for r in rows if float(r["traj_err_max"]) <= t]
            exact = [r for r in reach if r["scheme"].startswith("endpoint")
                     and float(r["energy_max_abs"]) <= EXACT_DE
                     and float(r["position_max_abs"]) <= EXACT_G]
            adams = sorted([r for r in reach if r["scheme"] == "cvode"],
                           key=lambda r: float(r["step_seconds_median"]))[:2]
            by_time = sorted(exact, key=lambda r: float(r["step_seconds_median"]))
            by_newton = sorted(exact, key=lambda r: int(r["newton_total"]))
            picked = []
            for r in by_time[:a.per_target] + by_newton[:a.per_target]:
                if r not in picked:
                    picked.append(r)
            counted = [(count(a.sim, run_args(model, duration, sample, r), cache), r) for r in picked]
            counted.sort(key=lambda x: x[0])
            best_adams = None
            for r in adams:
                n = count(a.sim, run_args(model, duration, sample, r), cache)
                if best_adams is None or n < best_adams[0]:
                    best_adams = (n, r)
            if not counted:
                print(f"| {t:g} | none reaches it | | | | | | | |")
                continue
            n, r = counted[0]
            if best_adams:
                na, ra = best_adams
                adams_cells = f"rtol {ra['rtol']} | {float(ra['traj_err_max']):.2g} | {na / 1e6:.3g} M | **{n / na:.2f}x**"
            else:
                adams_cells = "none reaches it | | | exact wins"
            print(f"| {t:g} | {label(r)} | {float(r['traj_err_max']):.2g} | {r['newton_total']} | "
                  f"{n / 1e6:.3g} M | {adams_cells} |")
            for n2, r2 in counted[1:]:
                print(f"| | {label(r2)} | {float(r2['traj_err_max']):.2g} | {r2['newton_total']} | "
                      f"{n2 / 1e6:.3g} M | | | | |")


if __name__ == "__main__":
    main()
