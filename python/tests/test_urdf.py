"""A URDF robot stepped from Python gives the C++ run's joint states bit for
bit (joint_trace is the same Simulation driven from C++)."""

import subprocess

import numpy as np

import hamilton

STEPS = 300


def c_plus_plus_trace(program, model):
    out = subprocess.run([program, str(model), str(STEPS)], capture_output=True, text=True,
                         check=True).stdout
    rows = []
    for line in out.splitlines():
        fields = line.split()
        row = {"t": float.fromhex(fields[0])}
        for k in range(1, len(fields), 3):
            row[fields[k]] = (float.fromhex(fields[k + 1]), float.fromhex(fields[k + 2]))
        rows.append(row)
    return rows


def test_ur5_joint_states_equal_the_cpp_run(models, joint_trace):
    model = models / "urdf" / "ur5_robot.urdf"
    expected = c_plus_plus_trace(joint_trace, model)
    assert len(expected) == STEPS + 1
    sim = hamilton.Simulation.load(model)
    revolute = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                "wrist_2_joint", "wrist_3_joint"]
    assert all(j in sim.joints for j in revolute)
    moved = 0.0
    for k, row in enumerate(expected):
        if k:
            assert sim.step().ok
        assert sim.time() == row["t"]
        for name in revolute:
            js = sim.joint_state(name)
            assert js.names == ["angle"]
            assert (js.position[0], js.rate[0]) == row[f"{name}.angle"], (k, name)
        moved = max(moved, abs(sim.joint_state("shoulder_lift_joint").position[0]))
    assert moved > 1e-3            # the arm falls under gravity: the states are not trivial
    assert abs(sim.energy_change()) < 1e-13
    assert np.max(np.abs(sim.position_residuals())) < 1e-13
