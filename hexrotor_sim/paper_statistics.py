"""The paper's own statistics: one signal (1-D array) in, numbers out (definitions in ``docs/metrics.md``).

The paper's "maximum errors" of §4.2-4.3 are read off its box plots (Figs. 6-8, 11-13), which
MATLAB draws with Tukey's whiskers over the whole run; these reproduce that reading. The run's
other metrics are :mod:`hexrotor_sim.metrics` (which re-exports these).
"""

from __future__ import annotations

import math

import numpy as np

from hexrotor_sim.metrics import AXES_A, AXES_P, after

#: The spans (s, from the start) the whiskers are also taken over: the paper does not give the
#: span its box plots cover, and Tukey's whiskers depend on it (the whole run is the default).
WHISKER_WINDOWS: tuple[tuple[float, float], ...] = ((0.0, 1.0), (0.0, 2.0), (0.0, 5.0), (2.0, 10.0))


def window_suffix(window: tuple[float, float]) -> str:
    """The metric-key suffix of a whisker window: ``(0, 2)`` -> ``_w0_2``."""
    return f"_w{window[0]:g}_{window[1]:g}"


def in_window(t: np.ndarray, window: tuple[float, float]) -> np.ndarray:
    """Boolean mask of the samples with ``t0 <= t <= t1`` (to within a nanosecond)."""
    return (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)


def quartiles(x: np.ndarray) -> tuple[float, float, float]:
    """First quartile, median and third quartile of ``x``, MATLAB's ``prctile`` convention.

    The p-th percentile interpolates linearly between order statistics placed at
    ``(i - 0.5) / n`` (numpy's ``hazen`` method), as MATLAB's ``prctile`` and ``boxplot`` do.
    """
    q1, q2, q3 = np.percentile(np.asarray(x, dtype=float), [25.0, 50.0, 75.0], method="hazen")
    return float(q1), float(q2), float(q3)


def box_whiskers(x: np.ndarray, k: float = 1.5) -> tuple[float, float]:
    """Ends of the box plot's whiskers (Tukey): the most extreme samples within ``k`` IQR of the box.

    Lower end: the smallest sample ``>= Q1 - k IQR``; upper end: the largest ``<= Q3 + k IQR``
    (samples beyond are the outliers a box plot draws apart). Quartiles as :func:`quartiles`.
    """
    x = np.asarray(x, dtype=float)
    q1, _, q3 = quartiles(x)
    iqr = q3 - q1
    lo, hi = x[x >= q1 - k * iqr], x[x <= q3 + k * iqr]
    return float(lo.min()), float(hi.max())


def box_stats(x: np.ndarray, k: float = 1.5) -> dict[str, object]:
    """Everything a box plot draws, as matplotlib's ``Axes.bxp`` takes it (``med``, ``q1``, ``q3``, ``whislo``, ``whishi``, ``fliers``)."""
    x = np.asarray(x, dtype=float)
    q1, med, q3 = quartiles(x)
    lo, hi = box_whiskers(x, k)
    return {"med": med, "q1": q1, "q3": q3, "whislo": lo, "whishi": hi, "fliers": x[(x < lo) | (x > hi)]}


def kurtosis(x: np.ndarray, excess: bool = False) -> float:
    """Pearson's kurtosis ``m4 / m2^2`` of ``x`` (3 for a normal distribution); ``excess`` subtracts 3.

    Central moments with ``1/n`` (the biased estimator: MATLAB's ``kurtosis(x)``, scipy's
    ``kurtosis(x, fisher=False)``).
    """
    x = np.asarray(x, dtype=float)
    d = x - x.mean()
    m2, m4 = np.mean(d * d), np.mean(d**4)
    if not m2 > 0.0:  # a constant signal (or none): no kurtosis
        return math.nan
    k = float(m4 / (m2 * m2))
    return k - 3.0 if excess else k


def tracking_delay(t: np.ndarray, reference: np.ndarray, response: np.ndarray, max_lag: float = 1.0) -> float:
    """How far ``response`` lags ``reference`` (s): the lag of the peak of their cross-correlation.

    Over lags ``L`` of whole samples in ``[-max_lag, max_lag]``, the Pearson correlation of
    ``reference[i]`` with ``response[i + L]`` (their overlap, each with its mean removed); the
    peak is refined by a parabola through it and its two neighbours. Positive: the response
    is late. ``t`` is uniformly sampled. NaN when either signal is constant.
    """
    r, y = np.asarray(reference, dtype=float), np.asarray(response, dtype=float)
    dt = float(t[1] - t[0])
    n, m = len(r), int(round(max_lag / dt))
    m = min(m, n - 3)
    lags = np.arange(-m, m + 1)
    c = np.empty(len(lags))
    for j, lag in enumerate(lags):
        a, b = (r[: n - lag], y[lag:]) if lag >= 0 else (r[-lag:], y[: n + lag])
        a, b = a - a.mean(), b - b.mean()
        den = math.sqrt(float(a @ a) * float(b @ b))
        c[j] = float(a @ b) / den if den > 0 else -np.inf
    if not np.isfinite(c).any():  # a constant signal: nothing to correlate
        return math.nan
    i = int(np.argmax(c))
    shift = 0.0
    if 0 < i < len(c) - 1 and np.isfinite(c[i - 1 : i + 2]).all():
        c0, c1, c2 = c[i - 1], c[i], c[i + 1]
        den = c0 - 2.0 * c1 + c2
        shift = 0.5 * (c0 - c2) / den if den < 0 else 0.0
    return float((lags[i] + shift) * dt)


def narrower_pct(range_a: tuple[float, float], range_b: tuple[float, float]) -> float:
    """How much narrower the interval ``range_a`` is than ``range_b``, percent of ``range_b``'s width."""
    wa, wb = range_a[1] - range_a[0], range_b[1] - range_b[0]
    return float((1.0 - wa / wb) * 100.0)


def paper_statistics(series: dict[str, np.ndarray], attitude_only: bool, transient: float = 2.0) -> dict[str, float]:
    """The paper's statistics of one run (keys in ``docs/metrics.md``): box plot, median, kurtosis, delay.

    Whole run for the box plot, the median and the kurtosis (the paper's box plots span it;
    ``..._kurtosis_after_...`` is the kurtosis after ``transient`` too), and the whiskers over
    each of :data:`WHISKER_WINDOWS` too (keys with :func:`window_suffix`); the tracking delay
    after ``transient`` (the initial offset would dominate the correlation).
    Attitude errors in degrees, position errors in m.
    """
    t = series["t"]
    out: dict[str, float] = {}
    groups = [("att", AXES_A, np.degrees(series["att_error"]), "_deg")]
    if not attitude_only:
        groups.insert(0, ("pos", AXES_P, series["pos_error"], ""))
    for prefix, axes, err, unit in groups:
        for j, name in enumerate(axes):
            e = err[:, j]
            e = e[np.isfinite(e)]
            if len(e) < 4:
                continue
            lo, hi = box_whiskers(e)
            q1, med, q3 = quartiles(e)
            out[f"{prefix}_whisker_lo_{name}{unit}"] = lo
            out[f"{prefix}_whisker_hi_{name}{unit}"] = hi
            out[f"{prefix}_median_{name}{unit}"] = med
            out[f"{prefix}_iqr_{name}{unit}"] = q3 - q1
            out[f"{prefix}_kurtosis_{name}"] = kurtosis(e)
            tail = err[after(t, transient), j]
            tail = tail[np.isfinite(tail)]
            out[f"{prefix}_kurtosis_after_{name}"] = kurtosis(tail) if len(tail) >= 4 else math.nan
            out[f"{prefix}_max_abs_all_{name}{unit}"] = float(np.abs(e).max())
            for window in WHISKER_WINDOWS:
                w = err[in_window(t, window), j]
                w = w[np.isfinite(w)]
                if len(w) >= 4:
                    lo, hi = box_whiskers(w)
                    out[f"{prefix}_whisker_lo_{name}{unit}{window_suffix(window)}"] = lo
                    out[f"{prefix}_whisker_hi_{name}{unit}{window_suffix(window)}"] = hi
    if not attitude_only:
        mask = after(t, transient) & np.isfinite(series["ref_position"]).all(axis=1) & np.isfinite(series["position"]).all(axis=1)
        if mask.sum() > 10:
            for j, name in enumerate(AXES_P):
                out[f"pos_delay_{name}_s"] = tracking_delay(t[mask], series["ref_position"][mask, j], series["position"][mask, j])
    return out
