"""The paper's bowl from Python: the endpoint scheme's exact discrete energy
and end-of-step constraint, against the closed forms of the model."""

import numpy as np
import pytest

import hamilton

A = 0.5          # 1/m, z = A (x^2 + y^2)
G = 9.806555     # m/s^2
E0 = 0.5 * 0.2**2 + G * A * 1.0**2   # J: v0 = 0.2 m/s, z0 = A x0^2 with x0 = 1 m
SCALE = 4.9232775                    # J, the model's energy_scale


def test_run_five_seconds_conserves_energy_and_constraint(models):
    sim = hamilton.Simulation.load(models / "bowl.yaml")
    assert sim.initial_energy() == pytest.approx(E0, abs=1e-14)
    worst = {"dE": 0.0, "g": 0.0}

    def observer(state, sample):
        worst["dE"] = max(worst["dE"], abs(sample.energy - E0) / SCALE)
        x, y, z = state.q
        worst["g"] = max(worst["g"], abs(z - A * (x * x + y * y)))

    result = sim.run(5.0, observer)
    assert result.completed and result.last.ok and result.last.reason == ""
    assert result.steps == 5000 and sim.steps() == 5000
    assert sim.time() == pytest.approx(5.0, abs=1e-12)
    assert abs(sim.energy_change()) < 1e-12
    assert worst["dE"] < 1e-13       # every step, against the closed-form E0
    assert worst["g"] < 1e-14        # the surface, evaluated here from q
    assert isinstance(sim.state.q, np.ndarray) and sim.state.q.shape == (3,)
    assert np.max(np.abs(sim.position_residuals())) < 1e-14


def test_step_sizes_and_state(models):
    sim = hamilton.Simulation.load(models / "bowl.yaml")
    assert sim.dt == 1e-3 and sim.scheme == "endpoint"
    assert sim.step().ok
    assert sim.step(2.5e-3).ok
    assert sim.time() == pytest.approx(3.5e-3, abs=1e-15)
    s = sim.state
    assert s.t == sim.time() and s.lam.shape == (1,)
    body = sim.body_state("particle")
    np.testing.assert_array_equal(body.position, s.q)
    np.testing.assert_array_equal(body.velocity, s.v)
    np.testing.assert_array_equal(body.orientation, np.eye(3))
    np.testing.assert_array_equal(body.quaternion, [1.0, 0.0, 0.0, 0.0])
    assert sim.bodies == ["particle"] and sim.joints == ["bowl"]


def test_set_state_projects_onto_the_bowl(models):
    sim = hamilton.Simulation.load(models / "bowl.yaml")
    s = sim.state
    s.q[2] += 0.01                   # lift it off the surface: the arrays are views
    s.v[:] = [0.0, 0.5, 0.3]
    report = sim.set_state(s)
    assert report.position_residual_before == pytest.approx(0.01, abs=1e-15)
    x, y, z = sim.state.q
    assert abs(z - A * (x * x + y * y)) < 1e-14
    assert np.max(np.abs(sim.velocity_residuals())) < 1e-13
    assert sim.steps() == 0 and sim.energy_change() == 0.0
    with pytest.raises(hamilton.ModelError, match="violate the constraints"):
        s.q[2] += 0.01
        sim.set_state(s, policy="refuse")


def test_energy_is_exact_at_any_step_size(models):
    # Hamilton's law with the constraint at the step end: round-off energy at
    # a step 50 times the default.
    sim = hamilton.Simulation.load(models / "bowl.yaml", dt=0.05)
    assert sim.run(5.0).completed
    assert abs(sim.energy_change()) < 1e-13


def test_damped_chain_energy_account(models):
    # Dampers take energy out; the account books it, and E - E0 + dissipated
    # stays at round-off at every step (docs/theory.md, energy accounts).
    sim = hamilton.Simulation.load(models / "spring_mass_damper_chain.yaml")
    worst = {"balance": 0.0, "dissipated": 0.0}

    def observer(state, sample):
        worst["balance"] = max(worst["balance"], abs(sample.balance))
        worst["dissipated"] = sample.dissipated
        assert sample.supplied == 0.0

    assert sim.run(0.5, observer).completed
    assert worst["dissipated"] > 0.1                  # J, of a 24.5 J scale
    assert abs(sim.energy_change()) > 1e-3            # dE alone says little
    assert worst["balance"] < 1e-13 and abs(sim.energy_balance()) < 1e-13
