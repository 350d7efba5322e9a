#!/usr/bin/env python3
"""A parameter study over the double pendulum's initial angle: both rods
released from rest, straight, at angle theta from hanging down; for each
theta, how far the second rod swings relative to the first, and whether it
flips over, in 10 s. Runs are shared out among threads (the library releases
the GIL), each a hamilton.simulate() of the model text with its angle.

    PYTHONPATH=build/python /usr/bin/python3 apps/examples/python/double_pendulum_study.py --out study.png
"""

import argparse
import concurrent.futures
import math
import os
import pathlib

import matplotlib
import numpy as np

import hamilton

REPO = pathlib.Path(__file__).resolve().parents[3]
MODEL = REPO / "models" / "double_pendulum_by_joint_angles.yaml"
GIVEN = "joint_positions: {hinge1: -1.0471975511965976, hinge2: 0.7853981633974483}"


def run(template, theta, duration):
    # hinge1 is measured from the horizontal +x (hanging straight down: -pi/2).
    text = template.replace(GIVEN, f"joint_positions: {{hinge1: {theta - math.pi / 2!r}, hinge2: 0.0}}")
    text = text.replace("joint_velocities: {hinge1: 1.0, hinge2: -2.0}",
                        "joint_velocities: {hinge1: 0.0, hinge2: 0.0}")
    traj = hamilton.simulate(hamilton.load_yaml_string(text, source=f"theta={theta:.3f}"),
                             duration=duration, joints=["hinge2"])
    # The joint angle is reported in (-pi, pi]; unwrapped, |bend| > pi is a flip.
    bend = np.abs(np.unwrap(traj.joints["hinge2"].position[:, 0]))
    flipped = np.nonzero(bend > math.pi)[0]
    return (np.max(bend), traj.t[flipped[0]] if flipped.size else math.nan,
            np.max(np.abs(traj.energy_change)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--angles", type=int, default=24, help="thetas in (0, pi) (default 24)")
    parser.add_argument("--duration", type=float, default=10.0, help="s (default 10)")
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", default="double_pendulum_study.png")
    args = parser.parse_args()
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    hamilton.set_log_level("warn")     # not the loader's line per run

    template = MODEL.read_text()
    assert GIVEN in template, f"{MODEL}: the initial joint positions line changed"
    thetas = np.linspace(0.1, math.pi - 0.1, args.angles)
    with concurrent.futures.ThreadPoolExecutor(args.threads) as pool:
        rows = list(pool.map(lambda th: run(template, th, args.duration), thetas))
    print(f"{'theta (rad)':>11} {'max |bend| (rad)':>17} {'first flip (s)':>15} {'max |dE|':>10}")
    for theta, (bend, flip, dE) in zip(thetas, rows):
        print(f"{theta:11.3f} {bend:17.4f} {flip:15.3f} {dE:10.2e}")
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    top.semilogy(thetas, [r[0] for r in rows], "o-")
    top.axhline(math.pi, color="grey", linestyle=":", label="a flip: |bend| > pi")
    top.set_ylabel(f"max |hinge2 angle| in {args.duration:g} s (rad)")
    top.legend()
    bottom.plot(thetas, [r[1] for r in rows], "o")
    bottom.set_ylabel("first flip (s)")
    bottom.set_xlabel("initial angle theta from hanging (rad)")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"plot: {args.out}")


if __name__ == "__main__":
    main()
