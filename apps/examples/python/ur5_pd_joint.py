#!/usr/bin/env python3
"""A PD-controlled UR5 joint in a Python loop: the shoulder lift joint is
driven to a target angle by a motor torque (an InputLoad on the upper arm and
the opposite one on the shoulder) computed before every step from
joint_state(); the other joints hang free under gravity.

    PYTHONPATH=build/python /usr/bin/python3 apps/examples/python/ur5_pd_joint.py --target 0.5
"""

import argparse
import pathlib

import numpy as np

import hamilton

REPO = pathlib.Path(__file__).resolve().parents[3]
# The joint and its two links in ur5_robot.urdf (parent, then child).
JOINT, PARENT, CHILD = "shoulder_lift_joint", "shoulder_link", "upper_arm_link"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default=str(REPO / "models" / "urdf" / "ur5_robot.urdf"))
    parser.add_argument("--target", type=float, default=-0.5, help="rad (default -0.5)")
    parser.add_argument("--kp", type=float, default=2000.0, help="N m/rad (default 2000)")
    parser.add_argument("--kd", type=float, default=100.0, help="N m s/rad (default 100)")
    parser.add_argument("--duration", type=float, default=2.0, help="s (default 2)")
    args = parser.parse_args()

    model = hamilton.load_model(args.model)
    on_child = model.add_input_load(f"{JOINT}.motor", CHILD)
    on_parent = model.add_input_load(f"{JOINT}.motor_reaction", PARENT)
    sim = hamilton.Simulation(model)
    print(f"{'t (s)':>8} {'angle (rad)':>12} {'rate (rad/s)':>13} {'tau (N m)':>10}")
    report_every = round(0.25 / sim.dt)
    while sim.time() < args.duration - 1e-12:
        js = sim.joint_state(JOINT)
        tau = -args.kp * (js.position[0] - args.target) - args.kd * js.rate[0]
        axis = sim.reaction(JOINT).axes[:, 2]      # the hinge axis in world (joint frame z)
        on_child.set(np.zeros(3), tau * axis)
        on_parent.set(np.zeros(3), -tau * axis)
        result = sim.step()
        if not result.ok:
            raise SystemExit(f"ur5_pd_joint: step failed: {result.reason}")
        if sim.steps() % report_every == 0:
            print(f"{sim.time():8.3f} {js.position[0]:12.6f} {js.rate[0]:13.6f} {tau:10.3f}")
    final = sim.joint_state(JOINT).position[0]
    print(f"final angle {final:.4f} rad, target {args.target:.4f} rad; "
          f"elbow {sim.joint_state('elbow_joint').position[0]:.4f} rad (free)")


if __name__ == "__main__":
    main()
