"""Type stubs of flexarm's compiled core, the ``_flexarm`` pybind11 extension.

Hand-written from python/src/*.cpp. python/tests/test_stubs.py checks them against the built
module: every re-exported name has a stub, parameter names, order, keyword-only markers and
defaults match the bindings, and every runtime method and property is declared here.
"""

from typing import (Any, Callable, Dict, List, Literal, Optional, Sequence, Tuple, TypeAlias,
                    TypedDict, Union, overload)

import numpy as np
import numpy.typing as npt
from numpy.typing import ArrayLike

__version__: str

# ---- Aliases (stub-only) ---------------------------------------------------------------------

#: A float64 array as the extension returns it (Eigen vectors and matrices, numpy results).
_Array: TypeAlias = npt.NDArray[np.float64]
#: What a std::vector<double> argument accepts: any sequence of numbers, a 1-D array included.
_Floats: TypeAlias = Union[Sequence[float], npt.NDArray[np.floating[Any]]]
#: A segment of a Trajectory or JointMoves, spelled as in a scenario file.
_Segment: TypeAlias = Dict[str, Any]
_Elbow: TypeAlias = Literal["up", "down"]
_Feedforward: TypeAlias = Optional[Literal["none", "rigid_inverse_dynamics"]]
#: A control law written in Python: controller(t, q, v) -> tau (one torque per joint).
_ControllerFunction: TypeAlias = Callable[[float, _Array, _Array], ArrayLike]
#: A prescribed joint motion written in Python: motion(t) -> (theta, dtheta, ddtheta).
_MotionFunction: TypeAlias = Callable[[float], Tuple[ArrayLike, ArrayLike, ArrayLike]]


class _Energies(TypedDict):
    kinetic: float
    elastic: float
    gravity: float
    total: float


class _Modes(TypedDict):
    frequency_hz: _Array
    damping_ratio: _Array
    elastic_energy_fraction: _Array
    real_eigenvalues: _Array
    equilibrium: _Array


class _Linearization(TypedDict):
    A: _Array
    B: _Array
    M: _Array
    K: _Array
    D: _Array
    equilibrium: _Array
    holding_torques: _Array


class _JointSample(TypedDict):
    theta: _Array
    theta_rate: _Array
    theta_acceleration: _Array


class _TipSample(TypedDict):
    position: _Array
    velocity: _Array
    acceleration: _Array
    segment: int
    holding: bool


class _TipSamples(TypedDict):
    position: _Array
    velocity: _Array
    acceleration: _Array
    segment: npt.NDArray[np.int_]
    holding: npt.NDArray[np.bool_]


# ---- Errors ----------------------------------------------------------------------------------

class InputError(ValueError):
    """Bad input (a scenario key or a parameter); the message names the file and the key."""


# ---- The arm ---------------------------------------------------------------------------------

class LinkParameters:
    """The user-given properties of one link, SI units; modes = 0 gives a rigid link."""

    length: float
    """Link length, m."""
    mass_per_length: float
    """Mass per unit length rho A, kg/m."""
    flexural_rigidity: float
    """Bending stiffness EI, N m^2."""
    modes: int
    """Number of assumed modes of the link."""
    hub_inertia: float
    """Inertia of the joint's hub, kg m^2."""
    modal_damping: float
    """Damping ratio given to every mode of the link."""
    tip_mass: float
    """Point mass fixed to the link's tip (a motor's stator), kg."""
    tip_inertia: float
    """Rotary inertia of the tip mass about the tip, kg m^2."""
    mode_shapes: str
    """Assumed-mode family: 'clamped_free' (the paper's) or 'clamped_mass'."""
    thickness: float
    """Depth of the section across the bending plane, m (0: unknown; strains need it)."""
    stations: List[float]
    """Points along the link, m from its root, where moments and strains are output."""

    def __init__(self, length: float, mass_per_length: float, flexural_rigidity: float = 0.0,
                 *, modes: int = 2, hub_inertia: float = 0.0,
                 modal_damping: float = 0.0, tip_mass: float = 0.0, tip_inertia: float = 0.0,
                 mode_shapes: str = "clamped_free", thickness: float = 0.0,
                 stations: _Floats = ...) -> None:
        """A link from its length, mass per length, EI, mode count, hub inertia, damping and tip load."""
    @staticmethod
    def from_section(length: float, density: float, youngs_modulus: float, width: float,
                     thickness: float, *, modes: int = 2, hub_inertia: float = 0.0,
                     modal_damping: float = 0.0, tip_mass: float = 0.0, tip_inertia: float = 0.0,
                     mode_shapes: str = "clamped_free",
                     stations: _Floats = ...) -> LinkParameters:
        """A rectangular strip bent across its thickness (rho w t per length, EI = E w t^3/12)."""
    def __copy__(self) -> LinkParameters:
        """A copy."""
    def __deepcopy__(self, memo: Dict[int, Any]) -> LinkParameters:
        """A copy."""
    def __getstate__(self) -> Tuple[Any, ...]:
        """The fields, for pickle."""
    def __setstate__(self, arg0: Tuple[Any, ...]) -> None:
        """From pickle's fields."""


class Model:
    """The arm, built and checked once; the dynamics functions take it as first argument."""

    def __init__(self, links: Sequence[LinkParameters], *, payload_mass: float = 0.0,
                 payload_inertia: float = 0.0, gravity: float = 0.0,
                 geometric_stiffening: bool = False,
                 load_configuration: Optional[Sequence[float]] = None) -> None:
        """Links from base to tip, a payload at the last tip, gravity [m/s^2] along -y, the
        links' foreshortening (geometric stiffening) on or off, and the hub angles at which
        clamped-mass modes see their distal loads (default all zero)."""
    @staticmethod
    def from_scenario(path: str) -> Model:
        """The arm described by the ``arm:`` block of a scenario file."""
    @property
    def link_count(self) -> int:
        """Number of links N."""
    @property
    def coordinate_count(self) -> int:
        """Number of generalised coordinates n (links plus all modes)."""
    @property
    def joint_indices(self) -> List[int]:
        """Position of each theta_i in q, one per link."""
    @property
    def coordinate_names(self) -> List[str]:
        """Names of the coordinates (theta_1, d_1_1, ...), as in timeseries.csv."""
    @property
    def links(self) -> List[LinkParameters]:
        """A copy of the link parameters, base to tip."""
    @property
    def link_lengths(self) -> List[float]:
        """Length of each link, m."""
    @property
    def modes_per_link(self) -> List[int]:
        """Mode count of each link."""
    @property
    def payload_mass(self) -> float:
        """Payload mass at the tip, kg."""
    @property
    def payload_inertia(self) -> float:
        """Payload inertia at the tip, kg m^2."""
    @property
    def gravity(self) -> float:
        """Gravitational acceleration along -y, m/s^2."""
    @property
    def geometric_stiffening(self) -> bool:
        """Whether the links' foreshortening (centrifugal stiffening) is modelled."""
    @property
    def total_mass(self) -> float:
        """Mass of the links, their tip masses and the payload, kg."""
    @property
    def reach(self) -> float:
        """Sum of the link lengths, m."""
    def natural_frequencies(self, link: int, *, unit: str = "Hz") -> _Array:
        """Frequencies of one link as a cantilever carrying everything outboard of it (link from
        0), from its own modes (Rayleigh-Ritz for loaded clamped-free ones), Hz or unit='rad/s'."""
    def mode_shapes(self, link: int, x: ArrayLike, derivative: int = 0) -> _Array:
        """phi_ij(x) of a link at x [m], an array (modes, len(x)); derivative 1: phi', 2: phi''.
        Clamped-free shapes have |phi_ij(L)| = 2; clamped-mass shapes are not normalised."""
    def deformed_points(self, q: ArrayLike, points_per_link: int = 21,
                        magnification: float = 1.0) -> _Array:
        """Points along every link for state q, (links, points_per_link, 2) m, deflection scaled."""


def mass_matrix(model: Model, q: ArrayLike) -> _Array:
    """The symmetric generalised inertia matrix I(q), n x n."""
def forward_dynamics(model: Model, q: ArrayLike, v: ArrayLike,
                     torques: Optional[ArrayLike] = None) -> _Array:
    """Accelerations q'' at (q, v) under N joint torques or n generalised forces."""
def inverse_dynamics(model: Model, q: ArrayLike, v: ArrayLike, a: ArrayLike) -> _Array:
    """Generalised forces that produce the acceleration a at (q, v)."""
def velocity_products(model: Model, q: ArrayLike, v: ArrayLike) -> _Array:
    """The velocity-product (Coriolis and centrifugal) vector h(q, v)."""
def gravity_forces(model: Model, q: ArrayLike) -> _Array:
    """The generalised gravity force g(q)."""
def elastic_forces(model: Model, q: ArrayLike, v: ArrayLike) -> _Array:
    """Elastic plus modal damping forces K q + D v (zero on the joint rows)."""
def energies(model: Model, q: ArrayLike, v: ArrayLike) -> _Energies:
    """Kinetic, elastic, gravity and total energy of the state, J."""
def tip_position(model: Model, q: ArrayLike) -> _Array:
    """The last link's tip (x, y) with deflection, m."""
def tip_jacobian(model: Model, q: ArrayLike) -> _Array:
    """Derivative of the tip position with respect to q, 2 x n."""
def tip_deflections(model: Model, q: ArrayLike) -> _Array:
    """Tip deflection u_i(L_i) of every link, m."""
def closed_loop_modes(model: Model, theta: ArrayLike, kp: Optional[ArrayLike] = None,
                      kd: Optional[ArrayLike] = None) -> _Modes:
    """Modes of the arm linearised at rest at theta, PD gains acting as joint springs (or free)."""
def rotating_modes(model: Model, theta: ArrayLike, hub_rate: float) -> _Modes:
    """Modes of the links about a steady rotation of the first hub at hub_rate [rad/s]."""
def clamped_frequencies(model: Model, theta: ArrayLike, *, unit: str = "Hz") -> _Array:
    """Natural frequencies of the undamped arm with all joints locked at theta, Hz or rad/s."""


# ---- Scenarios -------------------------------------------------------------------------------

class Scenario:
    """A scenario file, parsed and checked (made by load_scenario or parse_scenario)."""

    @property
    def source(self) -> str:
        """Where the scenario came from (file name or given source name)."""
    def model(self) -> Model:
        """The scenario's arm as a Model."""
    def initial_state(self) -> Tuple[_Array, _Array]:
        """The initial state (q0, v0)."""
    @property
    def kp(self) -> Optional[_Array]:
        """Proportional gains of the control block, or None without one."""
    @property
    def kd(self) -> Optional[_Array]:
        """Derivative gains of the control block, or None without one."""
    @property
    def duration(self) -> float:
        """Simulated time, s."""
    @property
    def output_step(self) -> float:
        """Interval between output rows, s."""
    @property
    def rtol(self) -> float:
        """Relative tolerance of the integrator."""
    @property
    def atol(self) -> float:
        """Absolute tolerance of the integrator."""


def load_scenario(path: str) -> Scenario:
    """Read and check a scenario file; raises InputError naming the bad key."""
def parse_scenario(text: str, source: str = "<string>") -> Scenario:
    """Read and check scenario YAML text; ``source`` names it in error messages."""


# ---- Shapers ---------------------------------------------------------------------------------

class Shaper:
    """An input shaper: impulses of given amplitudes at given times (s, from 0)."""

    def __init__(self, amplitudes: _Floats, times: _Floats) -> None:
        """A shaper from its impulse amplitudes and times; checked for consistency."""
    @property
    def amplitudes(self) -> _Array:
        """Impulse amplitudes."""
    @property
    def times(self) -> _Array:
        """Impulse times, s."""
    @property
    def length(self) -> float:
        """Time of the last impulse, s: what it adds to a command's duration."""
    @property
    def delay(self) -> float:
        """Amplitude-weighted mean impulse time, s."""
    @property
    def amplitude_sum(self) -> float:
        """Sum of the amplitudes (1 for a unity-gain shaper)."""
    def __len__(self) -> int:
        """Number of impulses."""
    def time_scaled(self, factor: float) -> Shaper:
        """The same shaper with every impulse time multiplied by factor."""
    def normalised(self) -> Shaper:
        """The same shaper scaled so that its amplitudes sum to 1."""


def outputs() -> List[Dict[str, Any]]:
    """Every declared output: name (with placeholders), unit, description, in."""
def design_shaper(type: str, frequency_hz: float, damping_ratio: float = 0.0, *,
                  tolerance: float = 0.05, band_low: float = 0.8,
                  band_high: float = 1.2) -> Shaper:
    """Design a shaper of a named type (shaper_types()) for one mode; InputError if bad."""
def shaper_types() -> List[str]:
    """Names of the shaper types design_shaper knows."""
def design_multi_mode(type: str, frequencies_hz: _Floats, damping_ratios: _Floats,
                      tolerance: float = 0.05) -> Shaper:
    """One design per mode, convolved into a single shaper."""
def convolve(first: Shaper, second: Shaper) -> Shaper:
    """The convolution of two shapers (suppresses the modes of both)."""
@overload
def residual_vibration(shaper: Shaper, frequency_hz: float,
                       damping_ratio: float = 0.0) -> float:
    """Residual vibration V left by the shaper in a mode (0: none), relative to a step."""
@overload
def residual_vibration(shaper: Shaper,
                       frequency_hz: Union[Sequence[float], Sequence[Sequence[float]],
                                           npt.NDArray[Any]],
                       damping_ratio: float = 0.0) -> _Array:
    """Residual vibration V at every frequency of an array (same shape back)."""
def sensitivity_curve(shaper: Shaper, design_frequency_hz: float, damping_ratio: float = 0.0,
                      *, ratio_low: float = 0.0, ratio_high: float = 2.0,
                      points: int = 401) -> Tuple[_Array, _Array]:
    """(ratios, V): residual vibration against frequency ratio to the design frequency."""
def insensitivity_band(shaper: Shaper, design_frequency_hz: float, damping_ratio: float = 0.0,
                       *, tolerance: float = 0.05,
                       max_ratio: float = 4.0) -> Tuple[float, float]:
    """(low, high) frequency ratios around 1 between which V stays within tolerance."""
def shape_samples(samples: _Floats, dt: float, shaper: Shaper,
                  extend: bool = True) -> List[float]:
    """Shape a signal sampled every dt s; extend lengthens it so all delayed copies finish."""


# ---- Trajectories and rigid-arm kinematics ---------------------------------------------------

class Trajectory:
    """A tip path in the plane: a start point and rest-to-rest segments, then a hold."""

    def __init__(self, start: ArrayLike, segments: List[_Segment],
                 elbow: _Elbow = "up") -> None:
        """Start [x, y] m and segment dicts (line, arc, bspline) as in a scenario file."""
    @overload
    def evaluate(self, t: float) -> _TipSample:
        """Tip position, velocity, acceleration, segment and holding flag at time t."""
    @overload
    def evaluate(self, t: Union[Sequence[float], npt.NDArray[Any]]) -> _TipSamples:
        """The same at every time of an array: (len(t), 2) arrays and per-row flags."""
    @property
    def duration(self) -> float:
        """End time of the last segment, s."""
    @property
    def segment_count(self) -> int:
        """Number of segments."""
    @property
    def segment_times(self) -> List[float]:
        """Segment boundary times (segment_count + 1 of them), s."""
    @property
    def breakpoints(self) -> List[float]:
        """Times where the motion is not smooth (segment ends, acceleration jumps), s."""
    @property
    def start(self) -> _Array:
        """Start point [x, y], m."""
    @property
    def end(self) -> _Array:
        """End point [x, y], m."""
    def segment_length(self, index: int) -> float:
        """Arc length of one segment, m."""


class RigidArm:
    """Kinematics of a planar arm with straight rigid links."""

    def __init__(self, link_lengths: _Floats) -> None:
        """An arm with these link lengths, m."""
    @property
    def reach(self) -> float:
        """Sum of the link lengths, m."""
    @property
    def link_lengths(self) -> List[float]:
        """Length of each link, m."""
    def tip_position(self, theta: ArrayLike) -> _Array:
        """Forward kinematics: the tip p(theta), m."""
    def joint_positions(self, theta: ArrayLike) -> _Array:
        """Base, each joint and the tip, (N + 1, 2), m."""
    def jacobian(self, theta: ArrayLike) -> _Array:
        """Derivative of the tip with respect to the hub angles, 2 x N."""
    def inverse(self, tip: ArrayLike, elbow: _Elbow = "up") -> _Array:
        """Hub angles putting the tip at ``tip`` on that elbow branch; ValueError out of reach."""


class PathInverseKinematics:
    """Hub-angle reference theta_ref(t) that makes the rigid arm's tip follow a trajectory."""

    def __init__(self, trajectory: Trajectory, link_lengths: _Floats) -> None:
        """Inverse kinematics of the path; InputError off the workspace or near a singularity."""
    def evaluate(self, t: ArrayLike) -> _JointSample:
        """theta, theta_rate and theta_acceleration at time(s) t."""
    @property
    def initial_configuration(self) -> _Array:
        """Hub angles at the start of the path, rad."""
    @property
    def final_configuration(self) -> _Array:
        """Hub angles at the end of the path, rad."""
    @property
    def smallest_singularity_measure(self) -> float:
        """Closest approach to a singular configuration along the path."""


# ---- Controllers -----------------------------------------------------------------------------

class DigitalController:
    """A digital controller reading named measurements: step(t, y) -> tau once per sample."""

    def __init__(self, rate: float, step: Callable[[float, Dict[str, float]], ArrayLike],
                 measurements: Sequence[str],
                 noise: Optional[Union[float, Dict[str, float]]] = None,
                 quantization: Optional[Union[float, Dict[str, float]]] = None,
                 seed: int = 0, *, torque_limit: Optional[ArrayLike] = None) -> None:
        """Sample rate [Hz], the law, the outputs it reads, their noise and quantisation."""
    @property
    def rate(self) -> float:
        """Sample rate, Hz."""
    @property
    def measurements(self) -> List[str]:
        """The outputs step reads, in order."""


class PD:
    """PD control of the hub angles, optionally with rigid inverse-dynamics feed-forward."""

    def __init__(self, kp: ArrayLike, kd: ArrayLike, feedforward: _Feedforward = None, *,
                 torque_limit: Optional[ArrayLike] = None, sample_rate: float = 0.0) -> None:
        """Gains per joint, feed-forward, torque limit [N m], sample rate [Hz] (0: continuous)."""
    @property
    def kp(self) -> _Array:
        """Proportional gains, N m/rad."""
    @property
    def kd(self) -> _Array:
        """Derivative gains, N m s/rad."""


class PDDeflection:
    """PD on the hub angles plus feedback of each link's tip deflection and its rate."""

    def __init__(self, kp: ArrayLike, kd: ArrayLike, deflection_gain: ArrayLike,
                 deflection_rate_gain: ArrayLike, feedforward: _Feedforward = None, *,
                 torque_limit: Optional[ArrayLike] = None, sample_rate: float = 0.0) -> None:
        """PD gains plus deflection gains Ku [N m/m] and Kv [N m s/m] per joint."""


class StateFeedback:
    """Full-state feedback tau = tau_ref - K (x - x_ref) on x = [q, v]."""

    def __init__(self, K: ArrayLike, x_ref: Optional[ArrayLike] = None,
                 tau_ref: Optional[ArrayLike] = None, feedforward: _Feedforward = None, *,
                 torque_limit: Optional[ArrayLike] = None, sample_rate: float = 0.0) -> None:
        """Gain K (N x 2n); without x_ref the reference follows the command's hub angles."""
    @property
    def K(self) -> _Array:
        """The feedback gain, N x 2n."""


# ---- Commands --------------------------------------------------------------------------------

class Command:
    """A hub-angle command theta(t); made by the subclasses or by flexarm.shape."""

    def evaluate(self, t: float) -> _JointSample:
        """theta [rad], its rate and acceleration at time t [s]."""
    @property
    def rest_time(self) -> float:
        """Time at which the command comes to rest, s."""
    @property
    def part_times(self) -> List[float]:
        """Boundaries of the command's rest-to-rest parts, s."""
    @property
    def joint_count(self) -> int:
        """Number of joints commanded."""


class JointCommand(Command):
    """Hub angles from sampled arrays, interpolated by a natural cubic spline."""

    def __init__(self, t: _Floats, theta: ArrayLike) -> None:
        """Ascending times t (K,) and angles theta (K, N)."""


class PathCommand(Command):
    """The hub angles that make the rigid arm's tip follow a Trajectory."""

    def __init__(self, trajectory: Trajectory, link_lengths: _Floats,
                 start_theta: Optional[ArrayLike] = None) -> None:
        """Inverse kinematics of the trajectory, optionally seeded with start hub angles."""


class JointMoves(Command):
    """Joint-space moves from start angles: 'joint' and 'spin_up' segment dicts."""

    def __init__(self, start_theta: ArrayLike, segments: List[_Segment]) -> None:
        """Start hub angles [rad] and segment dicts (type, to or rate, duration, timing)."""


class HoldCommand(Command):
    """Hub angles held fixed."""

    def __init__(self, theta: ArrayLike) -> None:
        """The angles to hold, rad."""


class ShapedCommand(Command):
    """A command convolved with one or more shapers (see flexarm.shape)."""

    @property
    def added_motion_time(self) -> float:
        """How much later than the unshaped command this one comes to rest, s."""


# ---- Linearisation and LQR -------------------------------------------------------------------

def linearize(model: Model, theta: ArrayLike) -> _Linearization:
    """The arm linearised at rest at theta about its static equilibrium: A, B, M, K, D, ..."""
def lqr_weights(model: Model, theta: ArrayLike, *, tip_deflection: Optional[ArrayLike] = None,
                dtheta: Optional[ArrayLike] = None,
                tip_deflection_rate: Optional[ArrayLike] = None, modal: float = 0.0,
                torque: Optional[ArrayLike] = None) -> Tuple[_Array, _Array]:
    """(Q, R) LQR weight matrices from weights on angles, deflections, their rates and torques."""


# ---- Results and private helpers (used by flexarm._api and flexarm._result) --------------------

class NativeResult:
    """A run's rows and summary as held by the C++ library (flexarm.Result wraps it)."""

    @property
    def header(self) -> List[str]:
        """timeseries.csv's columns, in order."""
    @property
    def values(self) -> _Array:
        """The rows (rows, columns), a read-only view of the result's own storage."""
    @property
    def coordinate_names(self) -> List[str]:
        """Names of the columns of q."""
    @property
    def joint_indices(self) -> List[int]:
        """Position of each theta_i in q."""
    @property
    def source(self) -> str:
        """What the run came from (scenario file, text or 'simulate')."""
    @property
    def summary_json(self) -> str:
        """The run's summary.json text."""
    @property
    def sensitivity_keys(self) -> List[str]:
        """The scenario keys differentiated (run(..., sensitivities=[...]))."""
    def sensitivity(self, key: str, column: str) -> _Array:
        """d COLUMN / d KEY at every row."""
    def save(self, folder: str) -> None:
        """Write timeseries.csv and summary.json into folder."""


def _run_scenario_file(path: str, overrides: Sequence[Tuple[str, str]]) -> NativeResult:
    """Run a scenario file with (key path, YAML value) overrides."""
def _run_scenario_text(text: str, source: str,
                       overrides: Sequence[Tuple[str, str]]) -> NativeResult:
    """Run scenario YAML text with overrides."""
def _run_with_sensitivities(text: str, source: str, overrides: Sequence[Tuple[str, str]],
                            keys: Sequence[str]) -> NativeResult:
    """Run scenario YAML text with its forward sensitivities to the keys."""
def _read_text_file(path: str, kind: str) -> str:
    """A user's file (at most 64 MiB), or InputError naming it."""
def _fit(text: str, source: str, overrides: Sequence[Tuple[str, str]], parameters: Sequence[str],
         data_text: str, data_source: str, frequencies_text: str, frequencies_source: str,
         sigma: Dict[str, float],
         max_iterations: int) -> Tuple[str, str, Optional[NativeResult]]:
    """Calibrate: (fit.json text, fitted.yaml text, the fitted run or None)."""
def _shape(command: Command, shapers: Sequence[Shaper], scheme: str) -> ShapedCommand:
    """Shape a command as a whole ('whole') or per part ('overlapped', 'sequential')."""
def _simulate(model: Model, *, q0: Optional[ArrayLike] = None, v0: Optional[ArrayLike] = None,
              duration: float = 1.0, output_step: float = 1e-3,
              controller: Union[PD, PDDeflection, StateFeedback, _ControllerFunction,
                                None] = None,
              command: Union[Command, Trajectory, None] = None,
              prescribed: Union[Command, Trajectory, _MotionFunction, None] = None,
              sample_rate: float = 0.0, rtol: float = 1e-8, atol: float = 1e-10,
              method: Literal["bdf", "adams"] = "bdf",
              max_steps: int = 500000) -> NativeResult:
    """The native half of flexarm.simulate."""
def _lqr_gain(A: ArrayLike, B: ArrayLike, Q: ArrayLike,
              R: ArrayLike) -> Tuple[_Array, _Array, float]:
    """flexarm's own Riccati solver: (K, P, relative residual)."""


# ---- Sweeps ----------------------------------------------------------------------------------

class SweepPlan:
    """A sweep spec read and checked with its base scenario; flexarm.sweep drives it."""

    def __init__(self, spec: str, file: str = "") -> None:
        """spec: a spec file's path, or its YAML text with `file` naming it."""
    @property
    def header(self) -> str:
        """results.csv's first line."""
    @property
    def run_count(self) -> int:
        """Runs in the sweep."""
    @property
    def spec_text(self) -> str:
        """The spec's YAML text."""
    @property
    def spec_file(self) -> str:
        """The spec's file name (relative scenario paths start from its folder)."""
    @property
    def parameter_count(self) -> int:
        """Swept keys."""
    def rows(self, indices: Sequence[int]) -> List[str]:
        """The results.csv lines of these runs, simulated in order with the GIL released."""
    def resume(self, partial: str) -> Tuple[int, int, List[int]]:
        """Opens the partial file: (rows resumed, of them incomplete, pending indices)."""
    def merge(self, partial: str, results: str) -> None:
        """Writes results.csv from the partial file and removes it."""
