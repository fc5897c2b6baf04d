"""How sure a campaign's numbers are: Wilson intervals on success rates, paired tests of two pairs flown on the same samples.

* :func:`wilson`: the Wilson score interval of a binomial proportion (95 % by default), which
  keeps its coverage near 0 % and 100 % where the normal interval collapses to a point.
* :func:`mcnemar`: the exact McNemar test of two pairs' successes on the same samples: only the
  discordant samples (one succeeds, the other fails) count, and under "no difference" each
  is either way with probability 1/2, so the two-sided p-value is a binomial tail.
* :func:`paired_bootstrap`: the median of the per-sample differences of an error metric and
  a percentile bootstrap interval of it, resampling samples (so the pairing is kept).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

Z95 = 1.959963984540054  # the standard normal's 97.5 % quantile


def wilson(successes: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval ``(lo, hi)`` of the success probability from ``successes`` out of ``n`` (``(0, 1)`` when n = 0)."""
    if n <= 0:
        return 0.0, 1.0
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def mcnemar(a_only: int, b_only: int) -> float:
    """Exact two-sided McNemar p-value from the discordant counts: samples only A passed, samples only B passed.

    ``p = min(1, 2 P[X <= min(a_only, b_only)])`` with ``X ~ Binomial(a_only + b_only, 1/2)``
    (1 when there is no discordant sample).
    """
    n, k = a_only + b_only, min(a_only, b_only)
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0**n
    return min(1.0, 2.0 * tail)


def paired_differences(a: Sequence[float], b: Sequence[float]) -> np.ndarray:
    """Per-sample ``a - b`` of an error metric where a diverged sample's error is ``inf`` (both diverged: 0)."""
    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    with np.errstate(invalid="ignore"):
        d = x - y
    d[np.isinf(x) & np.isinf(y)] = 0.0
    return d


def paired_bootstrap(a: Sequence[float], b: Sequence[float], resamples: int = 4000, seed: int = 0, level: float = 0.95) -> tuple[float, float, float]:
    """Median of the paired differences ``a - b`` and its percentile bootstrap interval: ``(median, lo, hi)``.

    The samples are resampled with replacement (each draw keeps a sample's two values
    together); a median is robust to the diverged samples' infinite errors.
    """
    d = paired_differences(a, b)
    if not len(d):
        return float("nan"), float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    idx = rng.integers(len(d), size=(resamples, len(d)))
    medians = np.median(d[idx], axis=1)
    lo, hi = np.quantile(medians, [(1 - level) / 2, (1 + level) / 2])
    return float(np.median(d)), float(lo), float(hi)


def compare(a: Sequence[dict], b: Sequence[dict], metric: str = "pos_max") -> dict:
    """Two pairs' rows on the same samples (matched by ``sample``): success rates, the discordant counts, McNemar's p, the metric's paired bootstrap."""
    by = {r["sample"]: r for r in b}
    common = [(r, by[r["sample"]]) for r in a if r["sample"] in by]
    a_only = sum(1 for r, s in common if r["success"] and not s["success"])
    b_only = sum(1 for r, s in common if s["success"] and not r["success"])
    med, lo, hi = paired_bootstrap([r[metric] for r, _ in common], [s[metric] for _, s in common])
    n = max(len(common), 1)
    return {
        "samples": len(common),
        "success_a": sum(r["success"] for r, _ in common) / n,
        "success_b": sum(s["success"] for _, s in common) / n,
        "a_only": a_only,
        "b_only": b_only,
        "p": mcnemar(a_only, b_only),
        "median": med,
        "lo": lo,
        "hi": hi,
    }


def rate(successes: int, n: int) -> str:
    """``99.3 % (98.1-99.8)``: a success rate with its Wilson 95 % interval, in percent."""
    lo, hi = wilson(successes, n)
    return f"{successes / max(n, 1):.1%} ({100 * lo:.1f}-{100 * hi:.1f})"


def p_value(p: float) -> str:
    """A p-value as a table shows it."""
    return "<0.001" if p < 1e-3 else f"{p:.3f}"
