"""Scenario files: the user's unit of work, as validated YAML data.

A scenario holds the reference, the disturbances, the initial state, the plant's
parameter errors against the controllers' nominal model, faults, sensor noise and the
duration. Loading validates everything: an unknown key, a wrong type or a value out of
range is refused with a message naming the field (e.g. ``faults.0.rotor``).
The paper's scenarios ship in ``hexrotor_sim/scenarios``; ``docs/scenarios.md`` documents
every field.
"""

from __future__ import annotations

import warnings
from importlib import resources
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from hexrotor_sim.scenarios.expressions import ExpressionError, vector

Expr = str | float
Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
Expr3 = Annotated[list[Expr], Field(min_length=3, max_length=3)]


class ScenarioError(ValueError):
    """A scenario file is invalid; the message names the field."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=False, frozen=True, allow_inf_nan=False)


class PositionReferenceSpec(_Strict):
    """A position reference ``p_d(t)`` (m, world ENU) and yaw ``psi_d(t)`` (rad)."""

    kind: Literal["position"] = "position"
    position: Expr3
    yaw: Expr = 0.0


class AttitudeReferenceSpec(_Strict):
    """Attitude-only scenario: ``eta_d(t)`` (rad) and how the collective thrust is held."""

    kind: Literal["attitude"]
    attitude: Expr3
    thrust: Literal["weight", "tilt_compensated"] = "tilt_compensated"


class DisturbanceSpec(_Strict):
    """``d_v`` as an acceleration (m/s^2, world) and ``d_w`` as an angular acceleration (rad/s^2, body).

    ``divide_by_mass`` reads ``d_v`` as eq. 2 prints it, a force (N): the plant adds ``d_v / m``
    (the true mass) instead of ``d_v``.
    """

    acceleration: Expr3 = [0.0, 0.0, 0.0]
    angular_acceleration: Expr3 = [0.0, 0.0, 0.0]
    divide_by_mass: bool = False


class DrydenSpec(_Strict):
    """Dryden turbulence added to the wind velocity (:mod:`hexrotor_sim.plant.turbulence`).

    Give one of ``intensity`` (MIL-F-8785C low altitude: the wind speed at 20 ft of 15, 30,
    45 knots), ``w20`` (that wind speed, m/s) or ``sigma`` (u, v, w, m/s). The length scales
    follow the low-altitude model at ``altitude`` unless given.
    """

    intensity: Literal["light", "moderate", "severe"] | None = None
    w20: float | None = Field(None, ge=0.0, le=100.0)  # m/s at 20 ft
    sigma: Annotated[list[Annotated[float, Field(ge=0.0, le=50.0)]], Field(min_length=3, max_length=3)] | None = None
    length_scale: Annotated[list[Annotated[float, Field(gt=0.0, le=10000.0)]], Field(min_length=3, max_length=3)] | None = None
    altitude: float = Field(10.0, gt=0.0, le=304.8)  # m, below 1000 ft
    airspeed: float = Field(5.0, gt=0.0, le=200.0)  # m/s through the frozen field
    heading: float = 0.0  # rad, direction of u from the world x axis
    seed: int = Field(0, ge=0, le=2**63 - 1)

    @model_validator(mode="after")
    def _one(self) -> DrydenSpec:
        given = [k for k in ("intensity", "w20", "sigma") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(f"give exactly one of intensity, w20, sigma (got {given or 'none'})")
        return self


class WindSpec(_Strict):
    """Wind velocity field (m/s, world) and the linear drag that couples it to the vehicle.

    The plant adds ``drag_coefficient / m * (v_wind(t) - v)`` to the acceleration: gusts
    are written as expressions of ``t`` (e.g. ``2 + 1.5*exp(-(t-4)**2)``), turbulence as
    ``dryden`` (added to the velocity).
    """

    velocity: Expr3 = [0.0, 0.0, 0.0]
    drag_coefficient: float = Field(0.0, ge=0.0, le=100.0)  # N s/m
    dryden: DrydenSpec | None = None

    @model_validator(mode="after")
    def _drag(self) -> WindSpec:
        if self.dryden is not None and self.drag_coefficient == 0.0:
            raise ValueError("dryden: turbulence acts through the drag; set wind.drag_coefficient > 0")
        return self


class InitialState(_Strict):
    """Initial state; rotors start at the hover speed of the true vehicle."""

    position: Vec3 = [0.0, 0.0, 0.0]
    velocity: Vec3 = [0.0, 0.0, 0.0]
    attitude: Vec3 = [0.0, 0.0, 0.0]  # roll, pitch, yaw in rad
    angular_velocity: Vec3 = [0.0, 0.0, 0.0]


class VehicleSpec(_Strict):
    """The plant's truth relative to the controllers' nominal airframe."""

    mass_scale: float = Field(1.0, gt=0.1, le=10.0)
    inertia_scale: Annotated[list[Annotated[float, Field(gt=0.1, le=10.0)]], Field(min_length=3, max_length=3)] = [1.0, 1.0, 1.0]
    thrust_coefficient_scale: float = Field(1.0, gt=0.1, le=10.0)
    moment_coefficient_scale: float = Field(1.0, gt=0.1, le=10.0)
    arm_length_scale: float = Field(1.0, gt=0.1, le=10.0)
    motor_time_constant: float = Field(0.0, ge=0.0, le=1.0)
    rotor_speed_max: float | None = Field(None, gt=0.0, le=5000.0)


class FaultSpec(_Strict):
    """From ``time`` (s), rotor ``rotor`` (1..6) keeps ``efficiency`` of its thrust (0 = failed)."""

    rotor: int = Field(ge=1, le=6)
    time: float = Field(ge=0.0)
    efficiency: float = Field(0.0, ge=0.0, le=1.0)


class AllocationSpec(_Strict):
    """Whether the mixer learns of faults and re-allocates over the working rotors."""

    reallocate: bool = False
    detection_delay: float = Field(0.0, ge=0.0)


class NoiseSpec(_Strict):
    """White Gaussian noise on odometry (standard deviations, SI)."""

    position: float = Field(0.0, ge=0.0)
    velocity: float = Field(0.0, ge=0.0)
    attitude: float = Field(0.0, ge=0.0)
    angular_velocity: float = Field(0.0, ge=0.0)
    seed: int = Field(0, ge=0)


#: Topics a ``message_faults`` entry may name, with the node that receives them.
FAULT_TOPICS: dict[str, str] = {
    "odometry": "position_node and attitude_node",
    "command/trajectory": "position_node",
    "command/attitude": "attitude_node (with command/thrust: one setpoint)",
    "command/thrust": "attitude_node (with command/attitude: one setpoint)",
    "command/motor_speed": "sim_node (a lost command leaves the previous one applied)",
}


class MessageFaultSpec(_Strict):
    """Lost and late samples on one topic, as its receiver sees them, from ``start`` to ``end`` (s).

    ``drop`` is the probability that a sample is lost (drawn from the seed and the sample's
    stamp, so every receiver loses the same samples and a run is reproducible); ``delay`` (s)
    is how long after its stamp a sample becomes visible to the receiver.
    """

    topic: Literal["odometry", "command/trajectory", "command/attitude", "command/thrust", "command/motor_speed"]
    drop: float = Field(0.0, ge=0.0, le=1.0)
    delay: float = Field(0.0, ge=0.0, le=10.0)
    start: float = Field(0.0, ge=0.0)
    end: float | None = Field(None, gt=0.0)
    seed: int = Field(0, ge=0, le=2**63 - 1)

    @model_validator(mode="after")
    def _window(self) -> MessageFaultSpec:
        if self.end is not None and self.end <= self.start:
            raise ValueError(f"end ({self.end}) must be after start ({self.start})")
        return self


class PlantSpec(_Strict):
    """Which plant model flies the scenario (:mod:`hexrotor_sim.plant.section_models`).

    ``rigid_body`` (default) is the truthful 6-DOF plant; ``point_mass_ideal_attitude`` (the
    paper's §4.2 read as a position loop over an ideal attitude) and ``rotational_only``
    (§4.3: eq. 6 with R ~ I, position held) are the paper's section models.
    """

    model: Literal["rigid_body", "point_mass_ideal_attitude", "rotational_only"] = "rigid_body"


class MetricsSpec(_Strict):
    """How metrics are computed for this scenario."""

    transient: float = Field(2.0, ge=0.0)


class Scenario(_Strict):
    """One scenario (see module docstring and ``docs/scenarios.md``)."""

    name: str
    description: str = ""
    duration: float = Field(gt=0.0, le=86400.0)
    constants: dict[str, float] = {}
    reference: PositionReferenceSpec | AttitudeReferenceSpec = Field(discriminator="kind")
    disturbance: DisturbanceSpec = DisturbanceSpec()
    wind: WindSpec = WindSpec()
    initial_state: InitialState = InitialState()
    vehicle: VehicleSpec = VehicleSpec()
    faults: list[FaultSpec] = []
    allocation: AllocationSpec = AllocationSpec()
    odometry_noise: NoiseSpec = NoiseSpec()
    message_faults: list[MessageFaultSpec] = []
    plant: PlantSpec = PlantSpec()
    metrics: MetricsSpec = MetricsSpec()

    @field_validator("constants")
    @classmethod
    def _names(cls, v: dict[str, float]) -> dict[str, float]:
        for k in v:
            if not k.isidentifier() or k == "t":
                raise ValueError(f"constant name {k!r} must be an identifier other than 't'")
        return v

    @model_validator(mode="after")
    def _plant_model(self) -> Scenario:
        model = self.plant.model
        if model == "point_mass_ideal_attitude":
            if self.reference.kind != "position":
                raise ValueError("plant.model point_mass_ideal_attitude flies the position loop: it needs a position reference")
            if self.faults:
                raise ValueError("plant.model point_mass_ideal_attitude has no rotors: it takes no faults")
        if model == "rotational_only" and self.reference.kind != "attitude":
            raise ValueError("plant.model rotational_only holds the position: it needs an attitude reference")
        if model != "rigid_body" and self.message_faults:
            raise ValueError(f"plant.model {model} is a section model of the paper: message_faults need the rigid_body plant")
        return self

    @model_validator(mode="after")
    def _expressions(self) -> Scenario:
        # compile once to report bad expressions at load time, naming the field
        try:
            self.compile().check_finite(self.duration)
        except ExpressionError as exc:
            raise ValueError(str(exc)) from None
        return self

    # ------------------------------------------------------------------ compiled
    def compile(self) -> CompiledScenario:
        """Parse every expression (cached on the instance)."""
        cached = self.__dict__.get("_compiled")
        if cached is None:
            cached = CompiledScenario(self)
            self.__dict__["_compiled"] = cached
        return cached

    @property
    def is_attitude_only(self) -> bool:
        """True when the position loop is off (attitude scenario)."""
        return self.reference.kind == "attitude"


class CompiledScenario:
    """Expressions of a scenario compiled to callables."""

    def __init__(self, sc: Scenario) -> None:
        c = sc.constants
        ref = sc.reference
        if isinstance(ref, PositionReferenceSpec):
            self.position = vector(ref.position, c, "reference.position", derivatives=2)
            self.yaw = vector([ref.yaw], c, "reference.yaw", derivatives=1)
            self.attitude = None
        else:
            self.attitude = vector(ref.attitude, c, "reference.attitude", derivatives=2)
            self.position = self.yaw = None
        # the disturbances take the constants they name as arguments (a campaign varies them: parsed once)
        self.acceleration = vector(sc.disturbance.acceleration, c, "disturbance.acceleration", fold=False)
        self.angular_acceleration = vector(sc.disturbance.angular_acceleration, c, "disturbance.angular_acceleration", fold=False)
        self.wind = vector(sc.wind.velocity, c, "wind.velocity", fold=False)
        self.drag_coefficient = sc.wind.drag_coefficient
        self.dryden = sc.wind.dryden

    def check_finite(self, duration: float, samples: int = 201) -> None:
        """Refuse an expression (or a derivative the reference needs) that is not finite over the run."""
        t = np.linspace(0.0, duration, samples)
        fns = {"reference.position": self.position, "reference.yaw": self.yaw, "reference.attitude": self.attitude}
        fns.update({"disturbance.acceleration": self.acceleration, "disturbance.angular_acceleration": self.angular_acceleration, "wind.velocity": self.wind})
        for where, fn in fns.items():
            if fn is None:
                continue
            for order in range(fn.orders):
                what = where if order == 0 else f"{where} (derivative {order})"
                try:
                    with np.errstate(all="ignore"), warnings.catch_warnings():
                        warnings.simplefilter("error", np.exceptions.ComplexWarning)
                        values = fn.sample(t, order)
                except Exception as exc:  # overflow, complex values, ...: the expression is unusable
                    if "DiracDelta" in str(exc):
                        raise ExpressionError(f"{what}: has a step (sign/Heaviside) where a derivative is needed; use a smooth expression") from None
                    raise ExpressionError(f"{what}: cannot be evaluated over [0, {duration:g}] s: {type(exc).__name__}: {exc}") from None
                bad = ~np.isfinite(values)
                if bad.any():
                    i, j = np.argwhere(bad)[0]
                    raise ExpressionError(f"{what}[{j}]: not finite at t = {t[i]:g} s")


def _format(err: ValidationError, source: str) -> str:
    lines = [f"invalid scenario {source}:"]
    for e in err.errors():
        loc = ".".join(str(x) for x in e["loc"])
        msg = e["msg"].removeprefix("Value error, ")
        lines.append(f"  {loc or '(top level)'}: {msg}")
    return "\n".join(lines)


def scenario_dir() -> Path:
    """Folder of the scenarios shipped with the package."""
    return Path(str(resources.files("hexrotor_sim") / "scenarios"))


def available() -> list[str]:
    """Names of the shipped scenarios (``robustness/<name>`` for the robustness cases)."""
    root = scenario_dir()
    return sorted(str(p.relative_to(root).with_suffix("")) for p in root.rglob("*.yaml"))


def scenario_file(name_or_path: str | Path) -> Path:
    """The file of a shipped scenario name, or the path itself (what :func:`load` reads)."""
    p = Path(name_or_path)
    if not p.suffix and not p.exists():
        p = scenario_dir() / f"{name_or_path}.yaml"
        if not p.exists() and "/" not in str(name_or_path):
            p = scenario_dir() / "robustness" / f"{name_or_path}.yaml"
        if not p.exists():
            raise ScenarioError(f"no scenario named {name_or_path!r}; shipped: {', '.join(available())}")
    return p


def load(name_or_path: str | Path) -> Scenario:
    """Load a shipped scenario by name, or any scenario file by path."""
    p = scenario_file(name_or_path)
    try:
        with open(p, encoding="utf-8") as f:
            data = yaml.safe_load(f)
    except OSError as exc:
        raise ScenarioError(f"cannot read scenario {p}: {exc}") from None
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"scenario {p} is not UTF-8 text: {exc}") from None
    except yaml.YAMLError as exc:
        raise ScenarioError(f"scenario {p} is not valid YAML: {exc}") from None
    except (ValueError, TypeError, RecursionError) as exc:  # e.g. a date YAML accepts but Python does not (2001-02-30)
        raise ScenarioError(f"scenario {p} is not valid YAML: {type(exc).__name__}: {exc}") from None
    return from_dict(data, str(p))


def from_dict(data: object, source: str = "<dict>") -> Scenario:
    """Validate a scenario given as a mapping."""
    if not isinstance(data, dict):
        raise ScenarioError(f"invalid scenario {source}: top level must be a mapping")
    try:
        return Scenario.model_validate(data)
    except ValidationError as exc:
        raise ScenarioError(_format(exc, source)) from None
    except (RecursionError, MemoryError, OverflowError, TypeError, ArithmeticError) as exc:  # sympy/numpy on pathological input
        raise ScenarioError(f"invalid scenario {source}: {type(exc).__name__}: {exc}") from None
