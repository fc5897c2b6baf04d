"""The uncertainty axes of a margin search, each a ramp of levels written as an ordinary campaign file.

An axis is one kind of uncertainty with a magnitude (its *level*); what else a sample draws
(the start mismatch, the direction and onset of a gust, which rotor weakens, the signs of the
parameter errors, the noise and turbulence seeds) is drawn per sample, the same draws at every
level (the bases share ``seed_index`` 0: common random numbers), so a sample's success can only
change with the level. Every axis flies the paper's helix (with its d_v and d_w) on top.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

#: every sample's own start mismatch and the onset of a gust or a rotor loss
NUISANCE: dict[str, Any] = {
    "initial_state.position": {"normal": [0.0, 0.05], "size": 3},
    "initial_state.velocity": {"normal": [0.0, 0.1], "size": 3},
    "initial_state.attitude": {"normal": [0.0, 0.02], "size": 3},
    "constants.ux": {"normal": [0.0, 1.0]},
    "constants.uy": {"normal": [0.0, 1.0]},
    "constants.uz": {"normal": [0.0, 1.0]},
    "constants.t0": {"uniform": [3.0, 6.0]},
}
#: a one-second pulse from t0 (smooth edges, 50 ms) along the sample's random unit direction (ux, uy, uz)
_PULSE = "0.5*(tanh((t - t0)/0.05) - tanh((t - t0 - 1)/0.05))"
_DIR = [f"{u}/sqrt(ux**2 + uy**2 + uz**2)" for u in ("ux", "uy", "uz")]
_DV = ["0.5*sin(0.5*t)", "0.5*cos(0.3*t + pi/4)", "0.2"]  # the helix's (paper §4.4)
_DW = ["0.2 + 0.2*sin(t)", "0.15 + 0.1*sin(t)", "0.1*sin(t)"]
_SIGN = {"choice": [-1.0, 1.0]}


@dataclass(frozen=True)
class Axis:
    """One uncertainty axis: its levels, and how a level changes the helix.

    ``set(level)`` gives the ``set`` of one base, or of several (a list): the samples of a
    level are then split evenly between them (the two signs of a mass error, say).
    ``vary``: the axis's own per-sample draws, on top of :data:`NUISANCE`.
    """

    name: str
    title: str
    unit: str
    levels: tuple[float, ...]
    set: Callable[[float], list[dict]]
    vary: dict[str, Any] = field(default_factory=dict)


def _gust(level: float, slot: str, paper: list[str]) -> list[dict]:
    return [{"constants.A": float(level), slot: [f"{p} + A*{d}*{_PULSE}" for p, d in zip(paper, _DIR)]}]


def _mass(x: float) -> list[dict]:
    return [{"vehicle.mass_scale": 1.0 + x}, {"vehicle.mass_scale": 1.0 - x}]


def _inertia(x: float) -> list[dict]:  # times or divided by 1 + x per axis: the plant's inertia stays positive at any level
    return [{"vehicle.inertia_scale": [round((1.0 + x) ** s, 9) for s in signs]} for signs in ((1, 1, 1), (-1, -1, -1), (1, -1, 1), (-1, 1, -1))]


def _noise(x: float) -> list[dict]:
    return [{"odometry_noise": {"position": 0.01 * x, "velocity": 0.02 * x, "attitude": 0.0035 * x, "angular_velocity": 0.01 * x, "seed": 0}}]


AXES: dict[str, Axis] = {
    a.name: a
    for a in (
        Axis("gust", "1 s gust, d_v", "m/s^2", (0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0), lambda x: _gust(x, "disturbance.acceleration", _DV)),
        Axis(
            "angular_gust", "1 s gust, d_w", "rad/s^2", (0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 16.0), lambda x: _gust(x, "disturbance.angular_acceleration", _DW)
        ),
        Axis("mass", "mass error (half the samples heavier, half lighter)", "fraction", (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7), _mass),
        Axis("inertia", "inertia error: each axis times or over 1 + level", "fraction", (0.0, 0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0), _inertia),
        Axis(
            "rotor_loss",
            "thrust lost by one rotor from 3-6 s (not told to the mixer)",
            "fraction",
            (0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8),
            lambda x: [{"faults": [{"rotor": 1, "time": 4.0, "efficiency": round(1.0 - float(x), 6)}]}],
            {"faults.0.rotor": {"choice": [1, 2, 3, 4, 5, 6]}, "faults.0.time": {"uniform": [3.0, 6.0]}},
        ),
        Axis(
            "delay",
            "odometry delay at both controllers (ticks of 4 ms)",
            "ms",
            (0.0, 8.0, 16.0, 24.0, 32.0, 40.0, 52.0, 68.0),
            lambda x: [{"message_faults": [{"topic": "odometry", "delay": x / 1000.0}] if x > 0 else []}],
        ),
        Axis("noise", "odometry noise, multiples of 1 cm, 2 cm/s, 0.2 deg, 0.01 rad/s", "x", (0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0), _noise),
        Axis(
            "dryden",
            "Dryden turbulence, wind at 20 ft (light 7.7, moderate 15.4, severe 23.2; drag 0.3 N s/m)",
            "m/s",
            (0.0, 7.7, 11.6, 15.4, 19.3, 23.2, 30.9, 38.6),
            lambda x: [{"wind.drag_coefficient": 0.3, "wind.dryden": {"w20": float(x), "airspeed": 5.0, "seed": 0}}],
        ),
    )
}


def campaign_file(axis: Axis, samples: int, seed: int, pairs: list[list[str]], success: dict, folder: Path) -> Path:
    """Write the axis's campaign (one base per level, ``samples`` each, shared draws) into ``folder``; its path."""
    vary = {**NUISANCE, **axis.vary}
    bases = []
    for x in axis.levels:
        parts = axis.set(x)
        if samples % len(parts):
            raise ValueError(f"axis {axis.name}: {samples} samples do not split into {len(parts)} equal parts")
        n = samples // len(parts)
        bases += [{"scenario": "helix", "samples": n, "seed_index": k * n, "set": own} for k, own in enumerate(parts)]
    data = {
        "name": f"margins_{axis.name}",
        "description": f"margin search on the helix: {axis.title}, levels {', '.join(f'{x:g}' for x in axis.levels)} {axis.unit}",
        "bases": bases,
        "seed": seed,
        "pairs": pairs,
        "success": success,
        "set": {"constants.ux": 1.0, "constants.uy": 0.0, "constants.uz": 0.0, "constants.t0": 4.0},
        "vary": vary,
        "batch_size": 96,  # two groups of a worker's 48 (runner.campaign.group_size)
        "mix_bases": True,  # the levels share the helix: a batch flies several levels
    }
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"margins_{axis.name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path
