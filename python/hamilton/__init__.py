"""libhamilton from Python: multibody dynamics by the direct solution of
Hamilton's law, constraints enforced at every step end.

    import hamilton
    sim = hamilton.Simulation.load("models/bowl.yaml")
    result = sim.run(5.0)
    print(result.completed, sim.energy_change(), sim.state.q)

    traj = hamilton.simulate("models/bowl.yaml", dt=1e-3, duration=5.0)
    traj.t, traj.q, traj.energy_change      # numpy arrays, one row per state

The names are those of the C++ facade (hamilton/simulation.hpp) in
snake_case; docs/python.md is the guided tour with a table of both.
"""

from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Union
import os

import numpy as np

from ._errors import ModelError, ModelFileError, OutputError
from ._hamilton import (
    BodyState,
    ConsistencyReport,
    InputLoad,
    JointReaction,
    JointState,
    Model,
    RunResult,
    Sample,
    Simulation,
    State,
    StepResult,
    StepStatus,
    load_model,
    load_yaml_string,
    set_log_level,
)
from . import _hamilton

__all__ = [
    "BodyState", "BodyTrajectory", "ConsistencyReport", "InputLoad", "JointReaction",
    "JointState", "JointTrajectory", "Model", "ModelError", "ModelFileError", "OutputError",
    "RunResult", "Sample", "Simulation", "State", "StepResult", "StepStatus", "Trajectory",
    "load_model", "load_yaml_string", "set_log_level", "simulate",
]


@dataclass
class JointTrajectory:
    """One joint's coordinates over a run: ``position`` and ``rate`` are
    (rows, len(names)) arrays, rad or m and per s."""
    names: List[str]
    position: np.ndarray
    rate: np.ndarray


@dataclass
class BodyTrajectory:
    """One body's pose and velocity over a run, world coordinates:
    position (rows, 3) m, orientation (rows, 3, 3) (columns: body axes),
    quaternion (rows, 4) (w, x, y, z), velocity (rows, 3) m/s,
    angular_velocity (rows, 3) rad/s."""
    position: np.ndarray
    orientation: np.ndarray
    quaternion: np.ndarray
    velocity: np.ndarray
    angular_velocity: np.ndarray


@dataclass
class Trajectory:
    """A whole run as arrays, one row per state: the initial state, then every
    step (for cvode and ida every output interval).

    t (s); q, v (rows, coordinates); lam (rows, constraint rows; the step's
    multipliers, NaN where a scheme has none); energy (J); energy_change
    ((E - E0) / scale); energy_projected_change (the same with v projected
    onto the velocity constraint); energy_balance ((E - E0 + dissipated -
    supplied) / scale: the energy no work accounts for, round-off for the
    endpoint schemes whatever dampers, friction, impacts or loads do);
    position_error (max |g|, m);
    velocity_error (max |G v + g_t|, m/s); joints and bodies by name when
    asked for. ``result`` is the RunResult: a failed step ends the arrays at
    the last good state and says why in ``result.last.reason``."""
    t: np.ndarray
    q: np.ndarray
    v: np.ndarray
    lam: np.ndarray
    energy: np.ndarray
    energy_change: np.ndarray
    energy_projected_change: np.ndarray
    energy_balance: np.ndarray
    position_error: np.ndarray
    velocity_error: np.ndarray
    result: RunResult
    initial_energy: float
    coordinate_names: List[str]
    scheme: str
    dt: float
    seconds: float  # wall time of the C++ run, with recording
    joints: Dict[str, JointTrajectory] = field(default_factory=dict)
    bodies: Dict[str, BodyTrajectory] = field(default_factory=dict)

    @property
    def completed(self) -> bool:
        """True when the whole duration was simulated."""
        return self.result.completed


def simulate(path_or_model: Union[str, "os.PathLike[str]", Model], *,
             dt: Optional[float] = None, duration: Optional[float] = None,
             scheme: Optional[str] = None,
             joints: Union[bool, Sequence[str]] = False,
             bodies: Union[bool, Sequence[str]] = False,
             **options) -> Trajectory:
    """Runs a model (a file path or a Model) for ``duration`` seconds (default:
    the model's) and returns the trajectory as numpy arrays, without a Python
    call per step (the GIL is released during the run).

    dt (s) and scheme default to the model's ``simulation:`` block; the other
    keyword options are those of Simulation (energy_scale, energy_limit,
    step_reduction, max_halvings, rtol, atol, cvode_method, ida_form, order,
    adaptive, formulation, project_velocities).
    joints=True records every joint that has coordinates (or give names);
    bodies=True records every body's pose (or give names)."""
    if dt is not None:
        options["dt"] = dt
    if duration is not None:
        options["duration"] = duration
    if scheme is not None:
        options["scheme"] = scheme
    raw = _hamilton._simulate(path_or_model, joints=_names(joints), bodies=_names(bodies),
                              **options)
    joint_series = {name: JointTrajectory(list(names), position, rate)
                    for name, (names, position, rate) in raw.pop("joints").items()}
    body_series = {name: BodyTrajectory(*arrays) for name, arrays in raw.pop("bodies").items()}
    return Trajectory(joints=joint_series, bodies=body_series, **raw)


def _names(asked):
    if isinstance(asked, (bool, type(None))):
        return bool(asked)
    if isinstance(asked, str):
        return [asked]
    return list(asked)
