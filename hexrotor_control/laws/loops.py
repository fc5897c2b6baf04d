"""The two loops as the nodes and the ROS-free runner both run them.

* :class:`PositionLoop`: position law -> attitude calculation (with limits), anti-windup
  from the limits back to the law. One call per position period.
* :class:`AttitudeLoop`: command filter -> attitude law -> mixer, anti-windup from rotor
  saturation back to the law. One call per attitude period.

Configuration is the ``ros__parameters`` tree of the ``position_node`` / ``attitude_node``
entries of a parameter file (``hexrotor_control/config/*.yaml``): the same file a ROS user
passes with ``--params-file``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from hexrotor_control.laws.attitude_calculation import AttitudeCalculation
from hexrotor_control.laws.attitude_kernel import attitude_constants, attitude_law_arrays, attitude_output, attitude_reference, attitude_tick
from hexrotor_control.laws.command_filter import CommandFilter
from hexrotor_control.laws.failsafe import ATTITUDE_FAILSAFE_PARAMS, INPUT_PARAMS, POSITION_FAILSAFE_PARAMS
from hexrotor_control.laws.mixer import Mixer
from hexrotor_control.laws.params import ParameterError, ParamSpec, load_ros_params, preset_paths, resolve
from hexrotor_control.laws.position_kernel import position_constants, position_law_arrays, position_output, position_reference, position_tick
from hexrotor_control.laws.registry import ATTITUDE, POSITION, Classes, get, names
from hexrotor_control.laws.trajectory import ReferenceGovernor
from hexrotor_control.laws.types import AttitudeSetpoint, PositionReference
from hexrotor_sim.plant.airframe import Airframe

#: the laws' classes by name, read from :mod:`~hexrotor_control.laws.registry` at each use
POSITION_CONTROLLERS, ATTITUDE_CONTROLLERS = Classes(POSITION), Classes(ATTITUDE)

#: Loop rates, shared by every node (``/**`` in the parameter files).
RATE_PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("position_rate", 50.0, 1.0, 1000.0, "Hz", "position loop rate (trajectory and position nodes)"),
    ParamSpec("attitude_rate", 250.0, 1.0, 5000.0, "Hz", "attitude loop rate (attitude node; sim odometry rate)"),
)
#: The controllers' model of the rotors' top speed (both control nodes; 0 = the nominal airframe's).
ROTOR_LIMIT_PARAM = ParamSpec(
    "rotor_speed_max",
    0.0,
    0.0,
    1e5,
    "rad/s",
    "rotor top speed the mixer clips at and the thrust limit scales with; 0: the nominal airframe's (a model change: docs/results.md)",
)


def position_node_params() -> tuple[ParamSpec, ...]:
    """The position node's own parameters; ``controller`` one of the registered position laws."""
    return (*RATE_PARAMS, ROTOR_LIMIT_PARAM, ParamSpec("controller", "ta_smrc", description="position law", choices=names(POSITION)))


def attitude_node_params() -> tuple[ParamSpec, ...]:
    """The attitude node's own parameters; ``controller`` one of the registered attitude laws."""
    return (
        *RATE_PARAMS,
        ROTOR_LIMIT_PARAM,
        ParamSpec("controller", "ga_stsmc", description="attitude law", choices=names(ATTITUDE)),
        ParamSpec("reallocate", True, description="re-allocate over working rotors when told of a rotor fault"),
    )


def controller_airframe(airframe: Airframe, node_params: Mapping[str, Any]) -> Airframe:
    """The airframe a loop is built on: ``airframe`` with the node's ``rotor_speed_max`` when that is set (> 0)."""
    w = float(node_params.get("rotor_speed_max", 0.0))
    return airframe if w <= 0.0 or w == airframe.rotor_speed_max else replace(airframe, rotor_speed_max=w)


def check_rates(position_rate: float, attitude_rate: float) -> int:
    """Attitude ticks per position tick; the rates must be integer multiples."""
    every = round(attitude_rate / position_rate)
    if every < 1 or abs(every * position_rate - attitude_rate) > 1e-9:
        raise ParameterError(f"parameter 'attitude_rate' ({attitude_rate}) must be an integer multiple of 'position_rate' ({position_rate})")
    return every


#: every graph node's publisher admission (``hexrotor_control.graph.node``): a ROS-free loop has no inputs to guard, so a bag's values are passed over
GRAPH_ONLY_PARAMS = ("admission", "extra_publishers")


def _split(tree: Mapping[str, Any], own: tuple[ParamSpec, ...], groups: Mapping[str, tuple[ParamSpec, ...]], where: str) -> tuple[dict, dict]:
    tree = {k: v for k, v in (tree or {}).items() if k not in GRAPH_ONLY_PARAMS}
    top = {k: v for k, v in tree.items() if not isinstance(v, Mapping)}
    nested = {k: v for k, v in tree.items() if isinstance(v, Mapping)}
    unknown = sorted(set(nested) - set(groups))
    if unknown:
        raise ParameterError(f"unknown parameter group(s) {unknown} for {where}; known: {sorted(groups)}")
    return resolve(own, top, where), {g: resolve(specs, nested.get(g), g) for g, specs in groups.items()}


def position_groups() -> dict[str, tuple[ParamSpec, ...]]:
    """Parameter groups of the position node (law gains and limits)."""
    return {
        **{k: c.PARAMS for k, c in POSITION_CONTROLLERS.items()},
        "limits": AttitudeCalculation.PARAMS,
        "governor": ReferenceGovernor.PARAMS,
        "failsafe": POSITION_FAILSAFE_PARAMS,
        "inputs": INPUT_PARAMS,
    }


def attitude_groups() -> dict[str, tuple[ParamSpec, ...]]:
    """Parameter groups of the attitude node (law gains and command filter)."""
    return {
        **{k: c.PARAMS for k, c in ATTITUDE_CONTROLLERS.items()},
        "command_filter": CommandFilter.PARAMS,
        "failsafe": ATTITUDE_FAILSAFE_PARAMS,
        "inputs": INPUT_PARAMS,
    }


@dataclass
class LoopConfig:
    """Validated parameters of both loops (as read from a ROS parameter file)."""

    position: dict[str, Any]
    position_groups: dict[str, dict[str, Any]]
    attitude: dict[str, Any]
    attitude_groups: dict[str, dict[str, Any]]

    @classmethod
    def from_trees(cls, position_tree: Mapping | None, attitude_tree: Mapping | None) -> LoopConfig:
        """Validate two ``ros__parameters`` trees."""
        p, pg = _split(position_tree or {}, position_node_params(), position_groups(), "position_node")
        a, ag = _split(attitude_tree or {}, attitude_node_params(), attitude_groups(), "attitude_node")
        check_rates(p["position_rate"], p["attitude_rate"])
        check_rates(a["position_rate"], a["attitude_rate"])
        return cls(p, pg, a, ag)

    @property
    def position_rate(self) -> float:
        """Position loop rate, Hz."""
        return self.position["position_rate"]

    @property
    def attitude_rate(self) -> float:
        """Attitude loop rate, Hz."""
        return self.attitude["attitude_rate"]

    @classmethod
    def from_file(cls, path_or_name: str, position_controller: str | None = None, attitude_controller: str | None = None) -> LoopConfig:
        """Read a parameter preset (``paper``, ``bounded``, ``tuned``) or file by name, optionally overriding the laws.

        A convenience for notebooks and tests: the commands resolve a run's files once
        (:func:`hexrotor_control.tools.run_config.resolve_run`) and call :meth:`from_files`.
        ``tuned`` layers the pair's own overlay (:func:`~hexrotor_control.laws.params.preset_paths`).
        """
        return cls.from_files(preset_paths(path_or_name, position_controller, attitude_controller), position_controller, attitude_controller)

    @classmethod
    def from_files(cls, paths: Sequence[str | Path], position_controller: str | None = None, attitude_controller: str | None = None) -> LoopConfig:
        """Validate the parameters of ROS parameter files ``paths`` (each on top of the one before), optionally overriding the laws."""
        pt = load_ros_params(paths, "position_node")
        at = load_ros_params(paths, "attitude_node")
        if position_controller:
            pt["controller"] = position_controller
        if attitude_controller:
            at["controller"] = attitude_controller
        return cls.from_trees(pt, at)


def _rows3(x: np.ndarray, n: int) -> np.ndarray:
    """``x`` as ``n`` C-contiguous float rows of three (one row for all when it is one vector)."""
    a = np.ascontiguousarray(x, dtype=float)
    return a.reshape(n, 3) if a.size == 3 * n else np.ascontiguousarray(np.broadcast_to(a, (n, 3)))


class PositionLoop:
    """Reference governor (optional) + position law + attitude calculation, with saturation fed back as anti-windup.

    ``batch=B`` runs B vehicles at once (arrays with a leading batch axis); a vehicle whose
    law output is not finite is flagged in :attr:`bad` instead of raising.
    """

    def __init__(self, config: LoopConfig, airframe: Airframe, batch: int | None = None) -> None:
        airframe = controller_airframe(airframe, config.position)
        name = config.position["controller"]
        self.entry = get(POSITION, name)
        self.law = self.entry.law_class(config.position_groups[name], gravity=airframe.gravity, batch=batch)
        self.calc = AttitudeCalculation(airframe.mass, airframe.gravity, airframe.max_thrust, config.position_groups["limits"])
        self.governor = ReferenceGovernor(config.position_groups["governor"], batch=batch)
        self.dt = 1.0 / config.position["position_rate"]
        self.batch = batch
        self.last: AttitudeSetpoint | None = None
        self.force = np.zeros(3 if batch is None else (batch, 3))
        self.bad = np.zeros(batch or 1, dtype=bool)
        # the law's and the governor's parameters and state as position_tick takes them (views: updated in place)
        law_args = position_law_arrays(self.law, batch or 1)
        g = self.governor
        self._state = (g.offset, g._started, g._clipped, *law_args[2:4])
        self._constants = position_constants(self.dt, g, law_args, self.calc, batch is None, self.entry.anti_windup)
        self._surface = self.entry.sliding_surface

    def step(self, position: np.ndarray, velocity: np.ndarray, ref: PositionReference) -> AttitudeSetpoint:
        """One position period: setpoint for the attitude loop (``ref``: the scenario's reference, governed if enabled).

        One call of :func:`~hexrotor_control.laws.position_kernel.position_tick` (governor, law,
        attitude calculation, saturation back to both). One vehicle: a force that is not finite
        raises :class:`FloatingPointError` before the attitude calculation; a batch flags it in
        :attr:`bad` (its setpoint is NaN).
        """
        single = self.batch is None
        n = 1 if single else self.batch
        buf = np.empty(23 * n)  # governed position, velocity, acceleration; force; surface (5, n, 3); setpoints (n, 8)
        p, v, rp, rv, ra = (_rows3(x, n) for x in (position, velocity, ref.position, ref.velocity, ref.acceleration))
        if self.entry.compiled:
            ok = position_tick(self._constants, p, v, rp, rv, ra, float(ref.yaw), *self._state, buf)
        else:
            ok = self._python_tick(p, v, rp, rv, ra, ref, buf)
        rows, out = buf[: 15 * n].reshape(5, n, 3), buf[15 * n :].reshape(n, 8)
        u, s = (rows[3, 0], rows[4, 0]) if single else (rows[3], rows[4])
        if self._surface:
            self.law.sliding_surface = s
        if not ok:
            raise FloatingPointError(f"position law produced non-finite output {u}")
        if not single:
            self.bad = ~np.isfinite(u).all(axis=1)
        self.force = u
        if single:
            roll, pitch, yaw_sp, thrust, saturated = out[0, 0:5].tolist()
            sp = AttitudeSetpoint(roll, pitch, yaw_sp, thrust, saturated > 0.5, out[0, 5:8].copy())
        else:
            sp = AttitudeSetpoint(out[:, 0], out[:, 1], out[:, 2], out[:, 3], out[:, 4] > 0.5, out[:, 5:8])
        self.last = sp
        return sp

    def _python_tick(self, p: np.ndarray, v: np.ndarray, rp: np.ndarray, rv: np.ndarray, ra: np.ndarray, ref: PositionReference, buf: np.ndarray) -> bool:
        """:func:`~hexrotor_control.laws.position_kernel.position_tick` for a law without a compiled kernel: its phases around the law's ``update``."""
        c, (offset, started, clipped, _, frozen), n, one = self._constants, self._state, p.shape[0], self.batch is None
        position_reference(c, p, v, rp, rv, ra, offset, started, clipped, buf)
        rows = buf[: 15 * n].reshape(5, n, 3)
        governed = PositionReference(*(rows[i, 0].copy() if one else rows[i].copy() for i in range(3)), ref.yaw, ref.yaw_rate)
        u = self.law.update(self.dt, p[0] if one else p, v[0] if one else v, governed)
        s = self.law.sliding_surface if self._surface else np.nan
        ok = position_output(c, _rows3(u, n), _rows3(s, n), float(ref.yaw), frozen, clipped, buf)
        if self.entry.anti_windup:
            self.law.freeze_adaptation(frozen[0] if one else frozen)
        return ok


class AttitudeLoop:
    """Command filter + attitude law + mixer, with rotor saturation fed back as anti-windup.

    ``batch=B`` runs B vehicles at once, as :class:`PositionLoop` does.
    """

    def __init__(self, config: LoopConfig, airframe: Airframe, batch: int | None = None) -> None:
        nominal_speed = airframe.rotor_speed_max
        airframe = controller_airframe(airframe, config.attitude)
        self.airframe = airframe
        name = config.attitude["controller"]
        self.entry = get(ATTITUDE, name)
        self.law = self.entry.law_class(config.attitude_groups[name], inertia=airframe.inertia, batch=batch)
        self.dt = 1.0 / config.attitude["attitude_rate"]
        self.batch = batch
        self.filter = CommandFilter(self.dt, config.attitude_groups["command_filter"], input_period=1.0 / config.attitude["position_rate"])
        self.mixer = Mixer(airframe, reallocate=config.attitude["reallocate"], batch=batch, conditioning_speed=nominal_speed)
        shape = 3 if batch is None else (batch, 3)
        hover = airframe.mass * airframe.gravity
        self.set_setpoint(AttitudeSetpoint(0.0, 0.0, 0.0, hover) if batch is None else AttitudeSetpoint(*(np.full(batch, x) for x in (0.0, 0.0, 0.0, hover))))
        self.torque = np.zeros(shape)
        self.filtered = (np.zeros(shape), np.zeros(shape), np.zeros(shape))
        self.bad = np.zeros(batch or 1, dtype=bool)
        # the law's state as attitude_tick takes it (views of the law's arrays: updated in place), its constants in one array
        law_args = attitude_law_arrays(self.law, batch or 1)
        self._law_state = law_args[3:8]
        self._constants = attitude_constants(self.dt, self.filter, law_args, self.mixer, batch is None, self.entry.anti_windup)
        self._efficiency: tuple[np.ndarray, np.ndarray] | None = None  # the mixer's efficiencies and their (-1, 6) view
        self._surface = self.entry.sliding_surface

    def set_setpoint(self, sp: AttitudeSetpoint) -> None:
        """Latest setpoint from the position loop (held until the next)."""
        self.setpoint = sp
        self._angles = np.array([sp.roll, sp.pitch, sp.yaw]) if self.batch is None else np.stack([sp.roll, sp.pitch, sp.yaw], axis=-1)
        self._thrust = np.array([float(sp.thrust)]) if self.batch is None else np.ascontiguousarray(sp.thrust, dtype=float)
        self.filter.new_input(self._angles)
        self._filter_rows: tuple | None = None  # the filter's kernel inputs for this setpoint (CommandFilter.rows), made at the next step

    def step(self, eta: np.ndarray, omega: np.ndarray) -> np.ndarray:
        """One attitude period: six rotor speeds (rad/s), (6,) or (B, 6).

        One call of :func:`~hexrotor_control.laws.attitude_kernel.attitude_tick` (filter, law,
        mixer, saturation back to the law). One vehicle: a torque that is not finite raises
        :class:`FloatingPointError` before anything is mixed; a batch flags it in :attr:`bad`.
        """
        single = self.batch is None
        n = 1 if single else self.batch
        m = self.mixer
        out = np.empty(22 * n)  # filter value, rate, acceleration, torque, surface (5, n, 3); rotor speeds (n, 6); saturated (n,)
        if self._filter_rows is None:
            self._filter_rows = self.filter.rows(self._angles)
        r, rd, x, v = self._filter_rows
        eff = self._efficiency
        if eff is None or eff[0] is not m.efficiency:  # a rotor fault gives the mixer new efficiencies
            eff = self._efficiency = (m.efficiency, m.efficiency.reshape(-1, 6))
        eta = np.ascontiguousarray(eta, dtype=float).reshape(-1, 3)
        omega = np.ascontiguousarray(omega, dtype=float).reshape(-1, 3)
        if self.entry.compiled:
            ok = attitude_tick(self._constants, r, rd, self._thrust, eta, omega, x, v, *self._law_state, eff[1], m._pinv, out)
        else:
            ok = self._python_tick(r, rd, eta, omega, x, v, eff[1], out)
        rows = out[: 15 * n].reshape(5, n, 3)
        ed, edd, eddd, tau, s = rows[:, 0] if single else rows
        self.filtered = (ed, edd, eddd)
        if self._surface:
            self.law.sliding_surface = s
        if not ok:
            raise FloatingPointError(f"attitude law produced non-finite torque {tau}")
        if not single:
            self.bad = ~np.isfinite(tau).all(axis=1)
        self.torque = tau
        if single:
            m.saturated = bool(out[21] > 0.5)
            return out[15:21]
        m.saturated = out[21 * n :] > 0.5
        return out[15 * n : 21 * n].reshape(n, 6)

    def _python_tick(
        self, r: np.ndarray, rd: np.ndarray, eta: np.ndarray, omega: np.ndarray, x: np.ndarray, v: np.ndarray, eff: np.ndarray, out: np.ndarray
    ) -> bool:
        """:func:`~hexrotor_control.laws.attitude_kernel.attitude_tick` for a law without a compiled kernel: its phases around the law's ``update``."""
        c, frozen, n, one = self._constants, self._law_state[4], r.shape[0], self.batch is None
        attitude_reference(c, r, rd, x, v, out)
        rows = out[: 15 * n].reshape(5, n, 3)
        args = (eta, omega, rows[0], rows[1], rows[2])
        tau = self.law.update(self.dt, *(a[0].copy() if one else a.copy() for a in args))
        s = self.law.sliding_surface if self._surface else np.nan
        ok = attitude_output(c, _rows3(tau, n), _rows3(s, n), self._thrust, frozen, eff, self.mixer._pinv, out)
        if self.entry.anti_windup:
            self.law.freeze_adaptation(frozen[0] if one else frozen)
        return ok


def warm_up(kind: type[PositionLoop] | type[AttitudeLoop], config: LoopConfig, airframe: Airframe) -> None:
    """Step a throwaway loop once, so its compiled kernels are loaded before the flight.

    Loading one costs tens of ms; on the wall clock that would be a stall in the first tick,
    or at the first saturation (the mixer's bounded solver), which comes in flight. The
    attitude loop is stepped twice: within the rotors' range and beyond it.
    """
    z = np.zeros(3)
    loop = kind(config, airframe)
    if isinstance(loop, PositionLoop):
        loop.step(z, z, PositionReference())
    else:
        loop.step(z, z)
        loop.set_setpoint(AttitudeSetpoint(0.0, 0.0, 0.0, 100.0 * airframe.mass * airframe.gravity))  # beyond the rotors: the saturated path
        loop.step(z, z)
