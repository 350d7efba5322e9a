"""Joint coordinates set from Python are the ones read back."""

import numpy as np
import pytest

import hamilton


def test_set_joint_states_of_the_double_pendulum(models):
    sim = hamilton.Simulation.load(models / "urdf" / "double_pendulum.urdf")
    assert sim.joints == ["world_weld", "joint1", "joint2"]
    sim.set_joint_states({"joint1": hamilton.JointState(position=[0.3], rate=[0.0]),
                          "joint2": hamilton.JointState(position=[-0.2], rate=[0.1])})
    j1, j2 = sim.joint_state("joint1"), sim.joint_state("joint2")
    assert j1.position[0] == pytest.approx(0.3, abs=1e-12)
    assert j2.position[0] == pytest.approx(-0.2, abs=1e-12)
    assert j1.rate[0] == pytest.approx(0.0, abs=1e-12)
    assert j2.rate[0] == pytest.approx(0.1, abs=1e-12)
    assert np.max(np.abs(sim.position_residuals())) < 1e-13
    assert sim.steps() == 0
    sim.set_joint_state("joint2", rate=0.5)           # a number for a one-coordinate joint
    assert sim.joint_state("joint2").rate[0] == pytest.approx(0.5, abs=1e-12)
    before = sim.state
    with pytest.raises(hamilton.ModelError, match="joint 'joint1'.*1 coordinate; got 2"):
        sim.set_joint_state("joint1", position=[0.1, 0.2])
    np.testing.assert_array_equal(sim.state.q, before.q)
