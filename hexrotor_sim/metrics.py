"""Metrics of a run, computed from its time series (definitions in ``docs/metrics.md``).

Every function takes plain arrays, so the same code scores a ROS-free run and a recorded
bag. Axis order is x, y, z for position and roll, pitch, yaw for attitude.
"""

from __future__ import annotations

import math

import numpy as np

AXES_P = ("x", "y", "z")
AXES_A = ("roll", "pitch", "yaw")


def after(t: np.ndarray, transient: float) -> np.ndarray:
    """Boolean mask of samples at or after ``transient`` seconds."""
    return t >= transient - 1e-9


def max_abs(e: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """Per-column max |e| over masked samples."""
    return np.abs(e[mask]).max(axis=0) if mask.any() else np.full(e.shape[1], np.nan)


def rms(e: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """Per-column RMS over masked samples."""
    return np.sqrt(np.mean(e[mask] ** 2, axis=0)) if mask.any() else np.full(e.shape[1], np.nan)


def rise_time(t: np.ndarray, e: np.ndarray) -> float:
    """10-90 % rise time of one axis: from |e| <= 0.9 |e0| to |e| <= 0.1 |e0| (s).

    NaN when the run starts on the reference (|e0| < 1e-6) or never gets there.
    """
    e0 = abs(e[0])
    if e0 < 1e-6:
        return math.nan
    a = np.abs(e)
    i90 = np.argmax(a <= 0.9 * e0) if (a <= 0.9 * e0).any() else None
    i10 = np.argmax(a <= 0.1 * e0) if (a <= 0.1 * e0).any() else None
    if i90 is None or i10 is None:
        return math.nan
    return float(t[i10] - t[i90])


def settling_time(t: np.ndarray, e: np.ndarray, band: float) -> float:
    """First time after which |e| stays within ``band`` until the end (s); NaN if never."""
    outside = np.nonzero(np.abs(e) > band)[0]
    if outside.size == 0:
        return float(t[0])
    last = outside[-1]
    return float(t[last + 1]) if last + 1 < len(t) else math.nan


def overshoot(e: np.ndarray) -> float:
    """Largest excursion past the target against the initial error, percent (0 if none)."""
    e0 = e[0]
    if abs(e0) < 1e-9:
        return math.nan
    past = -np.sign(e0) * e
    return float(max(0.0, past.max()) / abs(e0) * 100.0)


def peak(t: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-column peak |x| and the time it occurs."""
    i = np.abs(x).argmax(axis=0)
    return np.abs(x)[i, np.arange(x.shape[1])], t[i]


def total_variation_rate(t: np.ndarray, w: np.ndarray) -> float:
    """Chattering measure: sum over rotors of |d w| per sample, divided by the duration ((rad/s)/s)."""
    if len(t) < 2:
        return math.nan
    return float(np.abs(np.diff(w, axis=0)).sum() / (t[-1] - t[0]))


def last_growth_time(t: np.ndarray, k: np.ndarray) -> np.ndarray:
    """Per-column last time an adaptive gain increased (s); NaN if it never did."""
    d = np.diff(k, axis=0) > 1e-12
    out = np.full(k.shape[1], np.nan)
    for j in range(k.shape[1]):
        idx = np.nonzero(d[:, j])[0]
        if idx.size:
            out[j] = t[idx[-1] + 1]
    return out


def score(
    series: dict[str, np.ndarray], transient: float, attitude_only: bool, gravity: float = 9.8, inertia: tuple = (0.035, 0.035, 0.06)
) -> dict[str, float]:
    """Flat dict of every metric of a run (keys like ``pos_max_x``, ``att_rms_roll``)."""
    t = series["t"]
    m: dict[str, float] = {}
    mask = after(t, transient)
    ea = np.degrees(series["att_error"])
    for name, v in zip(AXES_A, max_abs(ea, mask)):
        m[f"att_max_{name}_deg"] = float(v)
    for name, v in zip(AXES_A, rms(ea, mask)):
        m[f"att_rms_{name}_deg"] = float(v)
    m["att_max_deg"] = max(m["att_max_roll_deg"], m["att_max_pitch_deg"])
    if attitude_only:
        step = ea
        for j, name in enumerate(AXES_A):
            m[f"att_rise_{name}_s"] = rise_time(t, step[:, j])
            m[f"att_settle_{name}_s"] = settling_time(t, step[:, j], 0.02 * abs(step[0, j]))
            m[f"att_overshoot_{name}_pct"] = overshoot(step[:, j])
    else:
        ep = series["pos_error"]
        for name, v in zip(AXES_P, max_abs(ep, mask)):
            m[f"pos_max_{name}"] = float(v)
        for name, v in zip(AXES_P, rms(ep, mask)):
            m[f"pos_rms_{name}"] = float(v)
        m["pos_max_norm"] = float(np.linalg.norm(ep[mask], axis=1).max()) if mask.any() else math.nan
        m["pos_max_all_x"], m["pos_max_all_y"], m["pos_max_all_z"] = (float(v) for v in np.abs(ep).max(axis=0))
        for j, name in enumerate(AXES_P):
            m[f"pos_rise_{name}_s"] = rise_time(t, ep[:, j])
            m[f"pos_settle_{name}_s"] = settling_time(t, ep[:, j], 0.05)
        acc = series["force"] - np.array([0.0, 0.0, gravity])
        pk, tp = peak(t, acc)
        for j, name in enumerate(AXES_P):
            m[f"pos_input_peak_{name}"] = float(pk[j])
            m[f"pos_input_peak_{name}_t"] = float(tp[j])
    ang = series["torque"] / np.asarray(inertia)
    pk, tp = peak(t, ang)
    for j, name in enumerate(AXES_A):
        m[f"att_input_peak_{name}"] = float(pk[j])
        m[f"att_input_peak_{name}_t"] = float(tp[j])
    m["rotor_tv_rate"] = total_variation_rate(t, series["rotor_cmd"])
    if "rotor_saturated" in series:  # the runner knows; a recorded graph does not publish it
        m["rotor_saturated_frac"] = float(np.mean(series["rotor_saturated"]))
    if "k1" in series:
        for j, name in enumerate(AXES_A):
            m[f"k1_final_{name}"] = float(series["k1"][-1, j])
            m[f"k2_final_{name}"] = float(series["k2"][-1, j])
            m[f"k1_stop_{name}_s"] = float(last_growth_time(t, series["k1"])[j])
    return m
