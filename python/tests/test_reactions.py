"""Joint reactions from Python against hand statics, and the host's input
load (a torque holding a rod up) against the same statics."""

import numpy as np
import pytest

import hamilton

G = 9.81
BEAM = """
name: beam_on_two_supports
bodies:
  - name: beam
    type: rigid_body
    mass: 3.0                         # kg
    centre_of_mass: [0.6, 0, 0]       # m: a = 0.6 m from the hinge
    inertia: {ixx: 1e-4, iyy: 1.0, izz: 1.0}
    position: [0, 0, 0]
    orientation: {rpy: [0, 0, 0]}
joints:
  - name: hinge
    type: revolute
    bodies: [world, beam]
    frame_A: {position: [0, 0, 0], axis: [0, 1, 0]}
    frame_B: {position: [0, 0, 0], axis: [0, 1, 0]}
  - name: strut
    type: distance
    bodies: [beam, world]
    point_A: [2.0, 0, 0]              # L = 2 m
    point_B: [2.0, 0, -1.0]
effects:
  - type: gravity
    acceleration: [0, 0, -9.81]
"""


def test_beam_on_a_hinge_and_a_strut():
    # Statically determinate: the strut carries m g a / L, the hinge
    # m g (L - a) / L, with no torque at the hinge.
    m, L, a = 3.0, 2.0, 0.6
    sim = hamilton.Simulation(hamilton.load_yaml_string(BEAM))
    for _ in range(10):
        assert sim.step().ok
    hinge, strut = sim.reaction("hinge"), sim.reaction("strut")
    assert hinge.body == "beam" and strut.body == "beam"
    np.testing.assert_allclose(strut.point, [L, 0, 0], atol=1e-14)
    np.testing.assert_allclose(strut.force_world, [0, 0, m * G * a / L], atol=1e-11)
    np.testing.assert_allclose(hinge.force_world, [0, 0, m * G * (L - a) / L], atol=1e-11)
    np.testing.assert_allclose(hinge.torque_world, 0.0, atol=1e-11)
    assert hinge.force_magnitude() == pytest.approx(m * G * (L - a) / L, abs=1e-11)
    assert [r.joint for r in sim.reactions()] == ["hinge", "strut"]


def test_rod_released_horizontal_carries_a_quarter_of_its_weight(models):
    # S1: a uniform rod (1 kg, 1 m) released horizontal: its centre of mass
    # starts at 3 g / 4, so the hinge carries m g / 4.
    sim = hamilton.Simulation.load(models / "S1_pendulum.yaml")
    np.testing.assert_allclose(sim.reaction("hinge1").force_world, [0, 0, G / 4], atol=1e-12)


def test_an_input_torque_holds_the_rod_up(models):
    # The weight's moment about the hinge, r x F = (0.5, 0, 0) x (0, 0, -m g),
    # is +m g / 2 about world y; the opposite torque holds the rod at rest,
    # and the hinge then carries the whole weight.
    model = hamilton.load_model(models / "S1_pendulum.yaml")
    motor = model.add_input_load("motor", "rod1")
    motor.set(force=[0, 0, 0], torque=[0, -G / 2, 0])
    np.testing.assert_array_equal(motor.torque, [0, -G / 2, 0])
    sim = hamilton.Simulation(model)
    for _ in range(200):
        assert sim.step().ok
    assert abs(sim.joint_state("hinge1").position[0]) < 1e-12
    np.testing.assert_allclose(sim.reaction("hinge1").force_world, [0, 0, G], atol=1e-10)
    with pytest.raises(hamilton.ModelError, match="input loads"):
        hamilton.Simulation(model)     # its System, with the load, is this simulation's
