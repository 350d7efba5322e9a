#!/usr/bin/env bash
# Runs the Google Benchmark targets and prints the numbers docs/performance.md
# quotes: per-step times (CPU time: the machine is shared), the chain's
# exponent of per-step time in N (least squares on log-log, N = 10..10000),
# and peak resident memory per chain size (one process each) with its fit.
#   scripts/bench.sh [build-dir] [extra bench_step arguments]
# The build dir must be configured with -DHAMILTON_BUILD_BENCHMARKS=ON.
set -euo pipefail
build=${1:-build}
shift || true
out=${BENCH_OUT:-$build/bench}
mkdir -p "$out"
"$build/benchmarks/bench_step" --benchmark_min_time=0.3 \
  --benchmark_out="$out/bench_step.json" --benchmark_out_format=json "$@"
: >"$out/memory.txt"
for n in 10 100 1000 10000; do "$build/benchmarks/chain_memory" "$n" 3 >>"$out/memory.txt"; done
python3 - "$out" <<'PY'
import json, math, sys
out = sys.argv[1]
runs = json.load(open(f"{out}/bench_step.json"))["benchmarks"]
def fit(xs, ys):
    lx = [math.log(x) for x in xs]; ly = [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)
def us(r):
    scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[r["time_unit"]]
    return r["cpu_time"] * scale
print("\nper-step CPU time (us)")
for r in runs:
    print(f'  {r["name"]:<28} {us(r):>12.3f}  {r.get("label", "")}  '
          f'newton {r.get("newton_per_step", 0):.2f} factorizations {r.get("factorizations_per_step", 0):.2f}')
for mode, label in ((0, "fresh"), (1, "reuse")):
    pts = [(int(r["name"].split("/")[1]), us(r)) for r in runs
           if r["name"].startswith("BM_Chain/") and r["name"].endswith(f"/{mode}")]
    pts = [p for p in pts if p[0] >= 10]
    if len(pts) >= 2:
        print(f"chain per-step exponent ({label}, N = {pts[0][0]}..{pts[-1][0]}): "
              f"{fit(*zip(*pts)):.3f}")
for solver in (0, 2):
    for mode, label in ((0, "fresh"), (1, "reuse")):
        pts = [(int(r["name"].split("/")[1]), us(r)) for r in runs
               if r["name"].startswith("BM_ChainSolver/")
               and r["name"].endswith(f"/{solver}/{mode}")]
        pts = [p for p in pts if p[0] >= 10]
        if len(pts) >= 2:
            print(f"chain per-step exponent ({'klu' if solver == 0 else 'block'} {label}, "
                  f"N = {pts[0][0]}..{pts[-1][0]}): {fit(*zip(*pts)):.3f}")
mem = [tuple(map(int, l.split())) for l in open(f"{out}/memory.txt")]
print("\npeak resident memory: links unknowns peak_kB")
for m in mem:
    print(f"  {m[0]:>6} {m[1]:>8} {m[3]:>10}")
print(f"memory exponent (N = {mem[0][0]}..{mem[-1][0]}): {fit([m[0] for m in mem], [m[3] for m in mem]):.3f}")
PY
