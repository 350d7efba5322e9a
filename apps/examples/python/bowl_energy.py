#!/usr/bin/env python3
"""The paper's bowl from Python: the endpoint scheme (constraints at the step
ends) keeps the discrete energy to round-off, the midpoint scheme lets it
grow. Runs both with hamilton.simulate() and plots dE(t) with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 apps/examples/python/bowl_energy.py --out bowl_energy.png
"""

import argparse
import pathlib

import matplotlib

REPO = pathlib.Path(__file__).resolve().parents[3]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default=str(REPO / "models" / "bowl.yaml"))
    parser.add_argument("--dt", type=float, default=1e-3, help="step, s (default 1e-3)")
    parser.add_argument("--duration", type=float, default=5.0, help="s (default 5)")
    parser.add_argument("--out", default="bowl_energy.png", help="the plot (PNG, SVG, PDF)")
    parser.add_argument("--show", action="store_true", help="also open a window")
    args = parser.parse_args()
    if not args.show:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    import hamilton

    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    for scheme in ("endpoint", "midpoint"):
        traj = hamilton.simulate(args.model, dt=args.dt, duration=args.duration, scheme=scheme)
        dE, g = np.abs(traj.energy_change), traj.position_error
        print(f"{scheme:9s} {traj.result.steps} steps, {traj.seconds * 1e3:.1f} ms: "
              f"max |dE| {dE.max():.3e}, max |g| {g.max():.3e} m"
              + ("" if traj.completed else f" ({traj.result.last.reason})"))
        top.semilogy(traj.t, np.maximum(dE, 1e-18), label=scheme)
        bottom.semilogy(traj.t, np.maximum(g, 1e-18), label=scheme)
    top.set_ylabel("|E - E0| / E0")
    bottom.set_ylabel("|g| (m)")
    bottom.set_xlabel("t (s)")
    top.set_title(f"particle in the bowl z = a (x^2 + y^2), h = {args.dt:g} s")
    top.legend()
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"plot: {args.out}")
    if args.show:
        plt.show()


if __name__ == "__main__":
    main()
