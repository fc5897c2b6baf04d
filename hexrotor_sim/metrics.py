"""Metrics of a run, computed from its time series (definitions in ``docs/metrics.md``).

Every function takes plain arrays, so the same code scores a ROS-free run and a recorded
bag. Axis order is x, y, z for position and roll, pitch, yaw for attitude.
"""

from __future__ import annotations

from collections.abc import Collection

import numpy as np

AXES_P = ("x", "y", "z")
AXES_A = ("roll", "pitch", "yaw")


def after(t: np.ndarray, transient: float) -> np.ndarray:
    """Boolean mask of samples at or after ``transient`` seconds."""
    return t >= transient - 1e-9


# Every metric below takes a run's series with the time axis second to last (``(..., n, k)``)
# or last (``(..., n)``), so the same definition scores one run or a batch of equally long runs
# along leading axes (:func:`score_batch`); it returns an array of the leading shape.


def max_abs(e: np.ndarray, mask: np.ndarray | slice) -> np.ndarray:
    """Per-column max |e| over the selected samples (a boolean mask or a slice of the time axis)."""
    x = e[..., mask, :]
    return np.abs(x).max(axis=-2) if x.shape[-2] else np.full(e.shape[:-2] + e.shape[-1:], np.nan)


def rms(e: np.ndarray, mask: np.ndarray | slice) -> np.ndarray:
    """Per-column RMS over the selected samples (a boolean mask or a slice of the time axis)."""
    x = e[..., mask, :]
    return np.sqrt(np.mean(x * x, axis=-2)) if x.shape[-2] else np.full(e.shape[:-2] + e.shape[-1:], np.nan)


def _selection(mask: np.ndarray) -> np.ndarray | slice:
    """``mask`` as a slice when it selects a run's tail (the usual case: a view, not a copy)."""
    i0 = int(np.argmax(mask)) if mask.any() else len(mask)
    return slice(i0, None) if mask[i0:].all() else mask


def rise_time(t: np.ndarray, e: np.ndarray) -> np.ndarray:
    """10-90 % rise time of one axis ``e`` (..., n): from |e| <= 0.9 |e0| to |e| <= 0.1 |e0| (s).

    NaN when the run starts on the reference (|e0| < 1e-6) or never gets there.
    """
    e0 = np.abs(e[..., 0])
    a = np.abs(e)
    c90, c10 = a <= 0.9 * e0[..., None], a <= 0.1 * e0[..., None]
    ok = (e0 >= 1e-6) & c90.any(axis=-1) & c10.any(axis=-1)
    return np.where(ok, t[c10.argmax(axis=-1)] - t[c90.argmax(axis=-1)], np.nan)


def settling_time(t: np.ndarray, e: np.ndarray, band: float | np.ndarray) -> np.ndarray:
    """First time after which |e| (..., n) stays within ``band`` until the end (s); NaN if never."""
    n = e.shape[-1]
    outside = np.abs(e) > np.asarray(band)[..., None]
    last = n - 1 - outside[..., ::-1].argmax(axis=-1)  # last index outside (when there is one)
    settled = t[np.minimum(last + 1, n - 1)]
    return np.where(~outside.any(axis=-1), t[0], np.where(last + 1 < n, settled, np.nan))


def overshoot(e: np.ndarray) -> np.ndarray:
    """Largest excursion past the target against the initial error of ``e`` (..., n), percent (0 if none)."""
    e0 = e[..., 0]
    past = -np.sign(e0)[..., None] * e
    with np.errstate(divide="ignore", invalid="ignore"):
        worst = past.max(axis=-1)
        pct = np.where(worst > 0.0, worst, 0.0) / np.abs(e0) * 100.0
    return np.where(np.abs(e0) < 1e-9, np.nan, pct)


def peak(t: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-column peak |x| (..., n, k) and the time it occurs."""
    a = np.abs(x)
    i = a.argmax(axis=-2)
    return np.take_along_axis(a, i[..., None, :], axis=-2)[..., 0, :], t[i]


def total_variation_rate(t: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Chattering measure: sum over rotors of |d w| per sample, divided by the duration ((rad/s)/s); ``w`` is (..., n, rotors)."""
    if len(t) < 2:
        return np.full(w.shape[:-2], np.nan)
    return np.abs(np.diff(w, axis=-2)).sum(axis=(-2, -1)) / (t[-1] - t[0])


def last_growth_time(t: np.ndarray, k: np.ndarray) -> np.ndarray:
    """Per-column last time an adaptive gain ``k`` (..., n, c) increased (s); NaN if it never did."""
    d = np.diff(k, axis=-2) > 1e-12
    last = d.shape[-2] - 1 - d[..., ::-1, :].argmax(axis=-2)
    return np.where(d.any(axis=-2), t[last + 1], np.nan)


def gain_growth_pct(k: np.ndarray, mask: np.ndarray | slice) -> np.ndarray:
    """Largest relative growth of an adaptive gain ``k`` (..., n, c) over the selected samples: 100 (k_last / k_first - 1), percent.

    Over the columns (axes); negative when every gain fell. NaN when nothing is selected.
    """
    x = k[..., mask, :]
    if not x.shape[-2]:
        return np.full(k.shape[:-2], np.nan)
    with np.errstate(divide="ignore", invalid="ignore"):
        return 100.0 * (x[..., -1, :] / x[..., 0, :] - 1.0).max(axis=-1)


#: The limit-cycle rule (:func:`limit_cycle`), stated once: a run limit-cycles after its
#: transient when ANY of these holds over the samples after the transient.
LIMIT_CYCLE_RULE = {
    "tilt_limit_frac": 0.05,  # the commanded tilt sits within 0.5 deg of the tilt limit > 5 % of the time (position runs)
    "rotor_sat_after_frac": 0.20,  # the mixer cuts the request > 20 % of the time ...
    "rotor_sat_onsets_per_s": 0.2,  # ... in bouts that start again and again (>= 0.2 a second; a lost rotor saturates for good)
    "att_osc_amp_deg": 3.0,  # roll or pitch error has a sustained oscillation of amplitude > 3 deg (both halves) ...
}
#: ... at a dominant frequency inside this band, Hz (below: drift, above: the loops' own chatter)
LIMIT_CYCLE_BAND_HZ = (0.2, 20.0)


def tilt_limit_fraction(setpoint: np.ndarray, mask: np.ndarray | slice, tilt_max_deg: float = 35.0, margin_deg: float = 0.5) -> np.ndarray:
    """Fraction of the selected samples whose commanded tilt ``acos(cos roll cos pitch)`` is within ``margin_deg`` of ``tilt_max_deg``.

    ``setpoint`` is (..., n, 3) roll, pitch, yaw (rad), as the position loop sent it.
    """
    x = setpoint[..., mask, :]
    if not x.shape[-2]:
        return np.full(setpoint.shape[:-2], np.nan)
    tilt = np.degrees(np.arccos(np.clip(np.cos(x[..., 0]) * np.cos(x[..., 1]), -1.0, 1.0)))
    return np.mean(tilt >= tilt_max_deg - margin_deg, axis=-1)


def dominant_oscillation(t: np.ndarray, x: np.ndarray, band: tuple[float, float] = LIMIT_CYCLE_BAND_HZ) -> tuple[np.ndarray, np.ndarray]:
    """Amplitude and frequency (Hz) of the strongest periodic component of ``x`` (..., n) inside ``band``.

    The least-squares line is removed (a step or a drift is not an oscillation) and only
    frequencies with at least two periods in the window count; the amplitude is that of a
    sinusoid with the power of the spectrum within a factor 1.25 of the peak frequency
    (``sqrt(2 P)``), so broadband noise of the same RMS gives a much smaller figure than a
    limit cycle does.
    """
    n = x.shape[-1]
    if n < 8:
        return np.full(x.shape[:-1], np.nan), np.full(x.shape[:-1], np.nan)
    dt = (t[-1] - t[0]) / (n - 1)
    band = (max(band[0], 2.0 / (n * dt)), band[1])
    u = np.linspace(-1.0, 1.0, n)
    y = x - x.mean(axis=-1, keepdims=True)
    y = y - u * (y @ u / (u @ u))[..., None]
    spec = np.fft.rfft(y, axis=-1)
    f = np.fft.rfftfreq(n, dt)
    power = 2.0 * np.abs(spec) ** 2 / n**2  # one-sided: a sinusoid of amplitude A gives A^2 / 2 in its bin
    power[..., 0] = 0.0
    inside = (f >= band[0]) & (f <= band[1])
    if not inside.any():
        return np.full(x.shape[:-1], np.nan), np.full(x.shape[:-1], np.nan)
    masked = np.where(inside, power, -1.0)
    k = masked.argmax(axis=-1)
    fp = f[k]
    near = (f >= fp[..., None] / 1.25) & (f <= fp[..., None] * 1.25) & inside
    return np.sqrt(2.0 * np.sum(np.where(near, power, 0.0), axis=-1)), fp


def sustained_oscillation(t: np.ndarray, e: np.ndarray, mask: np.ndarray | slice) -> tuple[np.ndarray, np.ndarray]:
    """The smaller, over the two halves of the selected samples, of the largest roll/pitch :func:`dominant_oscillation` amplitude, and its frequency.

    ``e`` is (..., n, 3) (roll, pitch, yaw); only roll and pitch count. A transient that dies
    out shows in one half only; a limit cycle in both.
    """
    ts, x = t[mask], e[..., mask, :2]
    n = ts.shape[0]
    if n < 16:
        return np.full(e.shape[:-2], np.nan), np.full(e.shape[:-2], np.nan)
    halves = []
    for sl in (slice(0, n // 2), slice(n // 2, n)):
        amp, freq = dominant_oscillation(ts[sl], np.moveaxis(x[..., sl, :], -1, -2))  # (..., 2)
        j = amp.argmax(axis=-1)[..., None]
        halves.append((np.take_along_axis(amp, j, -1)[..., 0], np.take_along_axis(freq, j, -1)[..., 0]))
    (a1, f1), (a2, f2) = halves
    return np.minimum(a1, a2), np.where(a2 <= a1, f2, f1)


def onsets_per_second(t: np.ndarray, flag: np.ndarray, mask: np.ndarray | slice) -> np.ndarray:
    """How often ``flag`` (..., n) switches on over the selected samples, per second (a flag that stays on has none)."""
    ts, x = t[mask], np.asarray(flag[..., mask], dtype=bool)
    if ts.shape[0] < 2:
        return np.full(flag.shape[:-1], np.nan)
    return np.sum(x[..., 1:] & ~x[..., :-1], axis=-1) / (ts[-1] - ts[0])


def limit_cycle(
    tilt_limit_frac: np.ndarray, rotor_sat_after_frac: np.ndarray, att_osc_amp_deg: np.ndarray, rotor_sat_onsets_per_s: np.ndarray | float = np.inf
) -> np.ndarray:
    """True where a run limit-cycles by :data:`LIMIT_CYCLE_RULE` (NaN components, e.g. no tilt for an attitude-only run, do not count)."""
    r = LIMIT_CYCLE_RULE

    def over(v: np.ndarray | float, key: str) -> np.ndarray:
        return np.nan_to_num(np.asarray(v, dtype=float), nan=-np.inf) > r[key]

    sat = over(rotor_sat_after_frac, "rotor_sat_after_frac") & (np.asarray(rotor_sat_onsets_per_s, dtype=float) >= r["rotor_sat_onsets_per_s"])
    return over(tilt_limit_frac, "tilt_limit_frac") | sat | over(att_osc_amp_deg, "att_osc_amp_deg")


def score(
    series: dict[str, np.ndarray], transient: float, attitude_only: bool, gravity: float = 9.8, inertia: tuple = (0.035, 0.035, 0.06)
) -> dict[str, float]:
    """Flat dict of every metric of a run (keys like ``pos_max_x``, ``att_rms_roll``)."""
    return {k: float(v) for k, v in score_batch(series, transient, attitude_only, gravity, inertia).items()}


def score_batch(
    series: dict[str, np.ndarray],
    transient: float,
    attitude_only: bool,
    gravity: float = 9.8,
    inertia: tuple = (0.035, 0.035, 0.06),
    only: Collection[str] | None = None,
) -> dict[str, np.ndarray]:
    """:func:`score` of runs of one time base: ``series["t"]`` is (n,), the others (..., n, ...); each metric an array of the leading shape.

    ``only``: the metrics wanted (a campaign's few); the groups none of them is in are not
    computed (the maximum errors and the rotor saturation always are). The same values either way.
    """

    def want(*keys: str) -> bool:
        return only is None or any(k in only for k in keys)

    t = series["t"]
    m: dict[str, np.ndarray] = {}
    mask = _selection(after(t, transient))
    ea = np.degrees(series["att_error"])
    for j, v in enumerate(max_abs(ea, mask).T):
        m[f"att_max_{AXES_A[j]}_deg"] = v
    if want(*(f"att_rms_{a}_deg" for a in AXES_A)):
        for j, v in enumerate(rms(ea, mask).T):
            m[f"att_rms_{AXES_A[j]}_deg"] = v
    r, p = m["att_max_roll_deg"], m["att_max_pitch_deg"]
    m["att_max_deg"] = np.where(p > r, p, r)  # max(roll, pitch) as Python's max orders them
    if attitude_only and not want(*(f"att_{k}_{a}_{u}" for k, u in (("rise", "s"), ("settle", "s"), ("overshoot", "pct")) for a in AXES_A)):
        pass
    elif attitude_only:
        for j, name in enumerate(AXES_A):
            step = ea[..., j]
            m[f"att_rise_{name}_s"] = rise_time(t, step)
            m[f"att_settle_{name}_s"] = settling_time(t, step, 0.02 * np.abs(step[..., 0]))
            m[f"att_overshoot_{name}_pct"] = overshoot(step)
    else:
        ep = series["pos_error"]
        for j, v in enumerate(max_abs(ep, mask).T):
            m[f"pos_max_{AXES_P[j]}"] = v
        for j, v in enumerate(rms(ep, mask).T):
            m[f"pos_rms_{AXES_P[j]}"] = v
    if not attitude_only and want("pos_max_norm", "pos_max_all_norm", *(f"pos_{k}_{a}" for k in ("max_all", "overshoot") for a in AXES_P)):
        ep = series["pos_error"]
        tail = ep[..., mask, :]
        m["pos_max_norm"] = np.linalg.norm(tail, axis=-1).max(axis=-1) if tail.shape[-2] else np.full(ep.shape[:-2], np.nan)
        for j, v in enumerate(np.abs(ep).max(axis=-2).T):
            m[f"pos_max_all_{AXES_P[j]}"] = v
        m["pos_max_all_norm"] = np.linalg.norm(ep, axis=-1).max(axis=-1)
        e0 = ep[..., 0, :]
        with np.errstate(invalid="ignore"):
            past = (-np.sign(e0)[..., None, :] * ep).max(axis=-2)  # how far the error went past zero, against its start
        for j, v in enumerate(np.where(np.abs(e0) > 1e-6, np.maximum(past, 0.0), np.nan).T):
            m[f"pos_overshoot_{AXES_P[j]}"] = v
    if not attitude_only and want(*(f"pos_{k}_{a}_s" for k in ("rise", "settle") for a in AXES_P)):
        ep = series["pos_error"]
        for j, name in enumerate(AXES_P):
            m[f"pos_rise_{name}_s"] = rise_time(t, ep[..., j])
            m[f"pos_settle_{name}_s"] = settling_time(t, ep[..., j], 0.05)
    if not attitude_only and want(*(f"pos_input_peak_{a}{s}" for a in AXES_P for s in ("", "_t"))):
        acc = series["force"] - np.array([0.0, 0.0, gravity])
        pk, tp = peak(t, acc)
        for j, name in enumerate(AXES_P):
            m[f"pos_input_peak_{name}"] = pk[..., j]
            m[f"pos_input_peak_{name}_t"] = tp[..., j]
    if want(*(f"att_input_peak_{a}{s}" for a in AXES_A for s in ("", "_t"))):
        ang = series["torque"] / np.asarray(inertia)
        pk, tp = peak(t, ang)
        for j, name in enumerate(AXES_A):
            m[f"att_input_peak_{name}"] = pk[..., j]
            m[f"att_input_peak_{name}_t"] = tp[..., j]
    if want("rotor_tv_rate"):
        m["rotor_tv_rate"] = total_variation_rate(t, series["rotor_cmd"])
    nan = np.full(ea.shape[:-2], np.nan)
    no_tilt = attitude_only or "setpoint" not in series
    m["tilt_limit_frac"] = nan if no_tilt else tilt_limit_fraction(series["setpoint"], mask)
    if want("tilt_limit_all_frac"):
        m["tilt_limit_all_frac"] = nan if no_tilt else tilt_limit_fraction(series["setpoint"], slice(None))
    m["att_osc_amp_deg"], m["att_osc_freq_hz"] = sustained_oscillation(t, ea, mask)
    if "setpoint_filtered" in series and "setpoint" in series and want(*(f"att_lag_max_{a}_deg" for a in AXES_A)):  # a graph's bag has no filter output
        lag = np.degrees((series["setpoint_filtered"] - series["setpoint"] + np.pi) % (2 * np.pi) - np.pi)
        for j, v in enumerate(max_abs(lag, mask).T):
            m[f"att_lag_max_{AXES_A[j]}_deg"] = v
    sat_after = nan
    if "rotor_saturated" in series:  # the runner knows; a recorded graph does not publish it
        m["rotor_saturated_frac"] = np.mean(series["rotor_saturated"], axis=-1)
        tail = series["rotor_saturated"][..., mask]
        sat_after = np.mean(tail, axis=-1) if tail.shape[-1] else nan
        m["rotor_sat_after_frac"] = sat_after
        onsets = m["rotor_sat_onsets_per_s"] = onsets_per_second(t, series["rotor_saturated"], mask)
    else:
        onsets = nan
    m["limit_cycle"] = limit_cycle(m["tilt_limit_frac"], sat_after, m["att_osc_amp_deg"], onsets).astype(float)
    if "k1" in series and want(*(f"k{i}_final_{a}" for i in (1, 2) for a in AXES_A), *(f"k1_stop_{a}_s" for a in AXES_A), "k_growth_pct"):
        stop = last_growth_time(t, series["k1"])
        for j, name in enumerate(AXES_A):
            m[f"k1_final_{name}"] = series["k1"][..., -1, j]
            m[f"k2_final_{name}"] = series["k2"][..., -1, j]
            m[f"k1_stop_{name}_s"] = stop[..., j]
        m["k_growth_pct"] = np.maximum(gain_growth_pct(series["k1"], mask), gain_growth_pct(series["k2"], mask))
    return m
