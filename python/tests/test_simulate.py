"""hamilton.simulate(): whole runs into numpy arrays, equal bit for bit to the
same run stepped from Python."""

import numpy as np
import pytest

import hamilton


def stepped(sim, duration):
    """The run simulate() does, one step() at a time: step i ends at
    t0 + i dt, from the index (not by adding dt), the last one landing on
    t_end (as Simulation::run does)."""
    t0 = sim.time()
    n = max(1, round(duration / sim.dt))
    rows = [sim.state]
    for i in range(1, n + 1):
        assert sim.step(step_end(t0, sim.dt, duration, i, n) - sim.time()).ok
        rows.append(sim.state)
    return rows


def step_end(t0, dt, duration, i, n):
    """Where step i of n ends (Simulation::run's step_end_time)."""
    return t0 + duration if i == n else t0 + i * dt


def test_bowl_arrays_equal_step_by_step(models):
    traj = hamilton.simulate(models / "bowl.yaml", dt=2e-3, duration=1.0)
    assert traj.completed and traj.result.steps == 500
    assert traj.t.shape == (501,) and traj.q.shape == (501, 3) and traj.lam.shape == (501, 1)
    assert traj.coordinate_names == ["particle.x", "particle.y", "particle.z"]
    sim = hamilton.Simulation.load(models / "bowl.yaml", dt=2e-3)
    rows = stepped(sim, 1.0)
    np.testing.assert_array_equal(traj.t, [s.t for s in rows])
    np.testing.assert_array_equal(traj.q, np.array([s.q for s in rows]))
    np.testing.assert_array_equal(traj.v, np.array([s.v for s in rows]))
    np.testing.assert_array_equal(traj.lam[1:], np.array([s.lam for s in rows[1:]]))
    assert traj.energy[-1] == sim.energy()
    assert np.max(np.abs(traj.energy_change)) < 1e-13
    assert np.max(traj.position_error) < 1e-14
    # energy_change against the energies themselves
    np.testing.assert_allclose(traj.energy_change, (traj.energy - traj.initial_energy) / 4.9232775,
                               rtol=0, atol=1e-16)


def test_joints_and_bodies_on_request(models):
    path = models / "urdf" / "double_pendulum.urdf"
    traj = hamilton.simulate(path, duration=0.2, joints=True, bodies=["link2"])
    sim = hamilton.Simulation.load(path)
    joints = ["joint1", "joint2"]      # those with coordinates (not the weld to the world)
    assert sim.joints == ["world_weld"] + joints
    assert list(traj.joints) == joints and list(traj.bodies) == ["link2"]
    n = len(traj.t)
    positions, rates, poses = {j: [] for j in joints}, {j: [] for j in joints}, []
    for k in range(n):
        if k:
            assert sim.step(step_end(0.0, sim.dt, 0.2, k, n - 1) - sim.time()).ok
        for j in joints:
            js = sim.joint_state(j)
            positions[j].append(js.position.copy())
            rates[j].append(js.rate.copy())
        poses.append(sim.body_state("link2"))
    for j in joints:
        assert traj.joints[j].names == ["angle"]
        np.testing.assert_array_equal(traj.joints[j].position, np.array(positions[j]))
        np.testing.assert_array_equal(traj.joints[j].rate, np.array(rates[j]))
    link2 = traj.bodies["link2"]
    np.testing.assert_array_equal(link2.position, [b.position for b in poses])
    np.testing.assert_array_equal(link2.orientation, [b.orientation for b in poses])
    np.testing.assert_array_equal(link2.quaternion, [b.quaternion for b in poses])
    np.testing.assert_array_equal(link2.angular_velocity, [b.angular_velocity for b in poses])
    # The quaternion and the matrix are the same rotation.
    w, x, y, z = link2.quaternion[-1]
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    np.testing.assert_allclose(R, link2.orientation[-1], atol=1e-13)


def test_a_failed_run_ends_the_arrays(models):
    traj = hamilton.simulate(models / "bowl.yaml", scheme="midpoint", energy_limit=1.0)
    assert not traj.completed
    assert "energy diverged" in traj.result.last.reason
    # The initial state and the 4201 good steps; the diverging one is not recorded.
    assert len(traj.t) == 4202 and traj.t[-1] == pytest.approx(4.201)


def test_a_model_may_be_simulated_twice(models):
    model = hamilton.load_model(models / "bowl.yaml")
    assert model.bodies == ["particle"] and model.settings["dt"] == 1e-3
    a = hamilton.simulate(model, duration=0.1)
    b = hamilton.simulate(model, duration=0.1)   # loaded again from its file
    np.testing.assert_array_equal(a.q, b.q)


def test_formulation_keyword_picks_the_step_and_keeps_the_solution(models):
    """formulation= as on the command line: the double pendulum on the
    reduced step (the default, auto, picks it on a small tree) and on the
    augmented one: the same trajectory and multipliers, different unknowns."""
    path = models / "S2_double_pendulum.yaml"
    runs = {f: hamilton.simulate(path, duration=0.2, formulation=f)
            for f in ("augmented", "reduced")}
    assert "reduced" in hamilton.Simulation.load(path).scheme_description
    assert "reduced" not in hamilton.Simulation.load(
        path, formulation="augmented").scheme_description
    a, r = runs["augmented"], runs["reduced"]
    assert a.completed and r.completed
    assert np.max(np.abs(a.q - r.q)) < 1e-12
    assert np.max(np.abs(a.lam[1:] - r.lam[1:])) < 1e-6 * np.max(np.abs(a.lam[1:]))
    with pytest.raises(hamilton.ModelError, match="formulation"):
        hamilton.simulate(path, duration=0.01, formulation="minimal")


def test_order_keyword_gives_fourth_order_with_exact_energy(models):
    """order=4 (the composed endpoint step) against a tight CVODE BDF run: the
    error falls by about 2^4 when dt halves, and the energy stays exact."""
    ref = hamilton.simulate(models / "bowl.yaml", scheme="cvode", cvode_method="bdf",
                            rtol=1e-13, atol=1e-15, dt=0.5, duration=1.0)
    errors = []
    for dt in (1e-2, 5e-3):
        traj = hamilton.simulate(models / "bowl.yaml", dt=dt, duration=1.0, order=4)
        assert traj.completed
        assert np.max(np.abs(traj.energy_change)) < 1e-13
        errors.append(np.max(np.abs(traj.q[-1] - ref.q[-1])))
    observed = np.log2(errors[0] / errors[1])
    assert 3.7 < observed < 4.3, (errors, observed)


def test_energy_balance_column_is_round_off_where_energy_is_not(models):
    """A box sliding and stopping on an incline: friction takes 5.2 J of 9 J,
    so energy_change is far from zero, but the balance that books friction's
    work (E - E0 + dissipated - supplied) stays at round-off every step."""
    traj = hamilton.simulate(models / "box_on_incline.yaml", duration=0.5)
    assert traj.completed
    assert traj.energy_balance.shape == traj.energy_change.shape
    assert traj.energy_balance[0] == 0.0
    assert np.min(traj.energy_change) < -0.5  # relative to the 9 J scale
    assert np.max(np.abs(traj.energy_balance)) < 1e-13
