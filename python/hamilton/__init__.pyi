# Type stub of the package hamilton (the extension module _hamilton and the
# pure-Python simulate()), for editors and type checkers. docs/python.md.
import enum
import os
from dataclasses import dataclass
from typing import Callable, Dict, List, Optional, Protocol, Sequence, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._errors import ModelError as ModelError
from ._errors import ModelFileError as ModelFileError
from ._errors import OutputError as OutputError

_Path = Union[str, "os.PathLike[str]"]
_Array = NDArray[np.float64]

class StepStatus(enum.Enum):
    Ok = ...
    NotConverged = ...
    Diverged = ...
    Singular = ...
    NonFinite = ...
    SolverError = ...
    ContactReached = ...

class State:
    """t (s), q, v (system coordinates), lam (multipliers; C++ lambda); the
    arrays are views into this State."""
    t: float
    q: _Array
    v: _Array
    lam: _Array
    def __init__(self, t: float = 0.0, q: Optional[ArrayLike] = None,
                 v: Optional[ArrayLike] = None, lam: Optional[ArrayLike] = None) -> None: ...
    def copy(self) -> State: ...

class StepResult:
    status: StepStatus
    reason: str
    newton_iterations: int
    step_reductions: int
    @property
    def ok(self) -> bool: ...
    def __bool__(self) -> bool: ...

class RunResult:
    last: StepResult
    steps: int
    @property
    def completed(self) -> bool: ...

class BodyState:
    position: _Array          # m, world (3,)
    orientation: _Array       # (3, 3), columns: body axes in world
    velocity: _Array          # m/s, world (3,)
    angular_velocity: _Array  # rad/s, world (3,)
    def __init__(self) -> None: ...
    @property
    def quaternion(self) -> _Array: ...  # (w, x, y, z)

class JointState:
    names: List[str]
    position: _Array  # rad or m
    rate: _Array      # rad/s or m/s
    def __init__(self, position: Optional[ArrayLike] = None,
                 rate: Optional[ArrayLike] = None) -> None: ...

class JointReaction:
    joint: str
    body: str
    point: _Array         # m, world
    axes: _Array          # (3, 3), columns: reporting frame axes in world
    force: _Array         # N, in axes
    torque: _Array        # N m, about point, in axes
    force_world: _Array   # N
    torque_world: _Array  # N m
    def force_magnitude(self) -> float: ...

class ConsistencyReport:
    position_residual_before: float
    velocity_residual_before: float
    position_moved: float
    velocity_moved: float
    iterations: int
    def moved_given_values(self) -> bool: ...

class Sample:
    energy: float
    energy_change: float
    energy_projected_change: float
    position_error: float
    velocity_error: float
    dissipated: float
    supplied: float
    balance: float

class InputLoad:
    @property
    def name(self) -> str: ...
    def set(self, force: ArrayLike, torque: ArrayLike = ...) -> None: ...
    @property
    def force(self) -> _Array: ...
    @property
    def torque(self) -> _Array: ...

class Model:
    name: str
    description: str
    source: str
    bodies: List[str]
    joints: List[str]
    @property
    def settings(self) -> Dict[str, object]: ...
    def add_input_load(self, name: str, body: str, point: ArrayLike = ...) -> InputLoad: ...

def load_model(path: _Path) -> Model: ...
def load_yaml_string(text: str, source: str = "<string>") -> Model: ...
def set_log_level(level: str) -> None: ...

class _Observer(Protocol):
    def __call__(self, state: State, sample: Sample) -> object: ...

class Simulation:
    def __init__(self, model: Model, *, scheme: str = ..., dt: float = ...,
                 energy_scale: float = ..., energy_limit: float = ...,
                 step_reduction: bool = ..., max_halvings: int = ...,
                 rtol: Optional[float] = ..., atol: Optional[float] = ...,
                 cvode_method: str = ..., ida_form: str = ...,
                 order: Optional[int] = ..., adaptive: bool = ...,
                 formulation: str = ..., project_velocities: bool = ...) -> None: ...
    @staticmethod
    def load(path: _Path, *, scheme: str = ..., dt: float = ...,
             energy_scale: float = ..., energy_limit: float = ...,
             step_reduction: bool = ..., max_halvings: int = ...,
             rtol: Optional[float] = ..., atol: Optional[float] = ...,
             cvode_method: str = ..., ida_form: str = ...,
                 order: Optional[int] = ..., adaptive: bool = ...,
                 formulation: str = ..., project_velocities: bool = ...) -> Simulation: ...
    def step(self, h: float = ...) -> StepResult: ...
    def run(self, t_end: float,
            observer: Optional[Union[_Observer, Callable[[State, Sample], object]]] = None
            ) -> RunResult: ...
    def time(self) -> float: ...
    def steps(self) -> int: ...
    @property
    def state(self) -> State: ...
    def set_state(self, state: State, policy: str = "project") -> ConsistencyReport: ...
    def energy(self) -> float: ...
    def initial_energy(self) -> float: ...
    def energy_change(self) -> float: ...
    def energy_balance(self) -> float: ...
    def position_residuals(self) -> _Array: ...
    def velocity_residuals(self) -> _Array: ...
    def body_state(self, name: str) -> BodyState: ...
    def set_body_state(self, state: State, name: str, body_state: BodyState) -> None: ...
    def joint_state(self, name: str) -> JointState: ...
    def set_joint_state(self, name: str, position: Union[JointState, ArrayLike, None] = None,
                        rate: Optional[ArrayLike] = None) -> ConsistencyReport: ...
    def set_joint_states(self, joints: Dict[str, JointState]) -> ConsistencyReport: ...
    def reactions(self) -> List[JointReaction]: ...
    def reaction(self, joint: str) -> JointReaction: ...
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def bodies(self) -> List[str]: ...
    @property
    def joints(self) -> List[str]: ...
    @property
    def dt(self) -> float: ...
    @property
    def scheme(self) -> str: ...
    @property
    def scheme_description(self) -> str: ...

@dataclass
class JointTrajectory:
    names: List[str]
    position: _Array  # (rows, coordinates)
    rate: _Array

@dataclass
class BodyTrajectory:
    position: _Array          # (rows, 3)
    orientation: _Array       # (rows, 3, 3)
    quaternion: _Array        # (rows, 4), w x y z
    velocity: _Array          # (rows, 3)
    angular_velocity: _Array  # (rows, 3)

@dataclass
class Trajectory:
    t: _Array
    q: _Array
    v: _Array
    lam: _Array
    energy: _Array
    energy_change: _Array
    energy_projected_change: _Array
    energy_balance: _Array
    position_error: _Array
    velocity_error: _Array
    result: RunResult
    initial_energy: float
    coordinate_names: List[str]
    scheme: str
    dt: float
    seconds: float
    joints: Dict[str, JointTrajectory]
    bodies: Dict[str, BodyTrajectory]
    @property
    def completed(self) -> bool: ...

def simulate(path_or_model: Union[_Path, Model], *, dt: Optional[float] = None,
             duration: Optional[float] = None, scheme: Optional[str] = None,
             joints: Union[bool, Sequence[str]] = False,
             bodies: Union[bool, Sequence[str]] = False,
             energy_scale: float = ..., energy_limit: float = ...,
             step_reduction: bool = ..., max_halvings: int = ...,
             rtol: Optional[float] = ..., atol: Optional[float] = ...,
             cvode_method: str = ..., ida_form: str = ...,
                 order: Optional[int] = ..., adaptive: bool = ...,
                 formulation: str = ..., project_velocities: bool = ...) -> Trajectory: ...
