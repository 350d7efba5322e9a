"""Simulations in Python threads: the GIL is released while the library
steps, and each thread's run equals the same run alone, bit for bit. (The
speed-up is measured, not asserted: docs/python.md.)"""

import threading

import numpy as np

import hamilton


def test_threads_run_in_parallel_and_match(models):
    ur5 = models / "urdf" / "ur5_robot.urdf"
    bowl = models / "bowl.yaml"
    alone = [hamilton.simulate(ur5, duration=0.1), hamilton.simulate(bowl, duration=2.0)]
    results = [None, None]

    def work(i, path, duration):
        results[i] = hamilton.simulate(path, duration=duration)

    threads = [threading.Thread(target=work, args=(0, ur5, 0.1)),
               threading.Thread(target=work, args=(1, bowl, 2.0))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(alone, results):
        assert b.completed
        np.testing.assert_array_equal(a.q, b.q)
        np.testing.assert_array_equal(a.v, b.v)


def test_python_runs_while_a_simulation_steps(models):
    # While another thread is inside run() (GIL released), this thread keeps
    # executing Python: it sees the run still going after counting.
    sim = hamilton.Simulation.load(models / "urdf" / "ur5_robot.urdf")
    started = threading.Event()

    def work():
        started.set()
        sim.run(2.0)

    t = threading.Thread(target=work)
    t.start()
    started.wait()
    count = sum(1 for _ in range(10000))
    still_running = t.is_alive()
    t.join()
    assert count == 10000 and still_running
    assert abs(sim.time() - 2.0) < 1e-12
