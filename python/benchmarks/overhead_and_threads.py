#!/usr/bin/env python3
"""What the Python layer costs, measured (docs/python.md quotes the output):

1. overhead: hamilton.simulate() of a long run against the same run by the
   command line (`multibody-sim run -q --summary-json -`, its wall_seconds:
   the run with its metrics, without process start and loading), the same
   with the trajectory written (`--out`, the data simulate() returns), and
   against a Python loop of sim.step();
2. threads: two simulate() calls in two Python threads against one alone,
   two one after the other, and two in two processes (no GIL at all: what
   the machine gives two runs at once).

Alternatives are interleaved, repeated, and the minimum is reported, as the
machine is shared. Usage (after the build):

    PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/overhead_and_threads.py \\
        --cli build/apps/multibody-sim/multibody-sim
"""

import argparse
import concurrent.futures
import json
import pathlib
import subprocess
import tempfile
import threading
import time

import hamilton

REPO = pathlib.Path(__file__).resolve().parents[2]


def cli_seconds(cli, model, duration, csv=None):
    """wall_seconds of `multibody-sim run`; with csv, writing the trajectory
    there (--out: t, q, v and the metrics per step, what simulate() returns)."""
    out = subprocess.run([cli, "--log-level", "warn", "run", str(model), "-q", "--duration",
                          str(duration), "--summary-json", "-"] + (["--out", csv] if csv else []),
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out)["wall_seconds"]


def simulate_seconds(model, duration):
    start = time.perf_counter()
    traj = hamilton.simulate(model, duration=duration)
    total = time.perf_counter() - start
    assert traj.completed
    return traj.seconds, total


def loop_seconds(model, duration):
    sim = hamilton.Simulation.load(model)
    start = time.perf_counter()
    while sim.time() < duration - 1e-12:
        sim.step()
        sim.energy_change()
    return time.perf_counter() - start


def two_threads(model, duration):
    threads = [threading.Thread(target=hamilton.simulate, args=(model,),
                                kwargs={"duration": duration}) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()


def run_ur5(duration):
    hamilton.set_log_level("error")
    return hamilton.simulate(REPO / "models/urdf/ur5_robot.urdf", duration=duration).completed


def timed(f, *args):
    """Wall seconds (a tuple, to be min()-ed)."""
    wall = time.perf_counter()
    f(*args)
    return (time.perf_counter() - wall,)


def main():
    parser = argparse.ArgumentParser(description="Python layer overhead and thread scaling")
    parser.add_argument("--cli", default=str(REPO / "build/apps/multibody-sim/multibody-sim"))
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    hamilton.set_log_level("error")   # not the URDF's joint-limit warning per load
    bowl, ur5 = REPO / "models/bowl.yaml", REPO / "models/urdf/ur5_robot.urdf"

    csv = str(pathlib.Path(tempfile.mkdtemp()) / "trajectory.csv")
    for model, duration in ((bowl, 100.0), (ur5, 2.0)):
        cli, cli_out, run, call, loop = [], [], [], [], []
        for _ in range(args.repeat):
            cli.append(cli_seconds(args.cli, model, duration))
            cli_out.append(cli_seconds(args.cli, model, duration, csv))
            r, c = simulate_seconds(model, duration)
            run.append(r)
            call.append(c)
            loop.append(loop_seconds(model, duration))
        steps = round(duration / 1e-3)
        print(f"{model.name}, {steps} steps (min of {args.repeat}, interleaved):")
        print(f"  multibody-sim run (wall_seconds)     {min(cli):8.4f} s")
        print(f"  multibody-sim run --out (CSV)        {min(cli_out):8.4f} s  "
              f"({min(cli_out) / min(cli):.3f} x; the trajectory written)")
        print(f"  simulate(): the C++ run, recording  {min(run):8.4f} s  "
              f"({min(run) / min(cli):.3f} x the CLI)")
        print(f"  simulate(): the whole call          {min(call):8.4f} s  "
              f"({min(call) / min(cli):.3f} x; with loading and arrays)")
        print(f"  Python loop of step()               {min(loop):8.4f} s  "
              f"({min(loop) / min(cli):.3f} x; no metrics)")

    one, seq, par, procs = [], [], [], []
    with concurrent.futures.ProcessPoolExecutor(2) as pool:
        list(pool.map(run_ur5, [1e-3, 1e-3]))              # the workers started and warm
        for _ in range(args.repeat):
            one.append(timed(lambda: hamilton.simulate(ur5, duration=1.0)))
            seq.append(timed(lambda: [hamilton.simulate(ur5, duration=1.0) for _ in range(2)]))
            par.append(timed(two_threads, ur5, 1.0))
            procs.append(timed(lambda: list(pool.map(run_ur5, [1.0, 1.0]))))
    print(f"threads, UR5 1000 steps per run (min wall of {args.repeat}, interleaved):")
    for label, rows in (("one run", one), ("two runs, one thread", seq),
                        ("two runs, two threads", par), ("two runs, two processes", procs)):
        print(f"  {label:24s} {min(rows)[0]:.4f} s")
    print(f"  two threads: {min(par)[0] / min(one)[0]:.2f} x the time of one run, "
          f"{min(seq)[0] / min(par)[0]:.2f} x faster than one after the other, "
          f"{min(par)[0] / min(procs)[0]:.2f} x the time of two processes")


if __name__ == "__main__":
    main()
