"""The verdict rules and helpers of the paper's claims (:mod:`hexrotor_control.tools.reproduce.claims`).

Verdict rule (lower-is-better figures): ours / paper <= 0.8 better, <= 1.25 reproduced,
otherwise worse by the ratio (:func:`verdict`); :class:`Claim` is one row of the claims
table, and the ``_axes``-style helpers read one figure per pair from a column's metrics.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from hexrotor_control.laws.registry import PAPER_PAIRS

Metrics = Mapping[str, float]
#: pair -> that pair's metrics in one column (None: not flown)
Getter = Callable[[str], "Metrics | None"]

PAIRS = tuple((f"{p}_{a}", p, a) for p, a in PAPER_PAIRS)
PROP, SMC, PID = (key for key, _, _ in PAIRS)
PAIR_NAMES = {PROP: "TA-SMRC+GA-STSMC", SMC: "SMC+SMC", PID: "PID+PID"}
XYZ, RPY = ("x", "y", "z"), ("roll", "pitch", "yaw")
#: |median| at or below this is "near zero" (m); the paper gives no threshold
MEDIAN_NEAR_ZERO = 0.02


def fmt(v: float | None, nd: int = 2) -> str:
    """A number, or ``n/a``."""
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "n/a"
    if v != 0 and abs(v) < 0.5 * 10.0**-nd:  # would print as zero: two significant digits
        return f"{v:.1e}"
    return f"{v:.{nd}f}"


def verdict(ours: float | None, paper: float, lower_is_better: bool = True) -> str:
    """Ours / paper <= 0.8 better, <= 1.25 reproduced, else worse (by the ratio); for magnitudes."""
    if ours is None or math.isnan(ours):
        return "not comparable (no value)"
    ours, paper = abs(ours), abs(paper)
    r = ours / paper if paper else (math.inf if ours else 1.0)
    if not lower_is_better:
        r = 1.0 / r if r else math.inf
    if r <= 0.8:
        return "better"
    if r <= 1.25:
        return "reproduced"
    return f"worse ({r:.1f}x)"


def close(ours: float | None, paper: float) -> str:
    """Two-sided: within a factor 1.25 either way reproduced, else off by the ratio."""
    if ours is None or math.isnan(ours):
        return "not comparable (no value)"
    if paper == 0 or ours == 0 or (ours > 0) != (paper > 0):
        return "different"
    r = max(ours / paper, paper / ours)
    return "reproduced" if r <= 1.25 else f"different ({r:.1f}x)"


_ORDER = ("worse", "different", "not comparable", "reproduced", "better")


def worst(vs: list[str]) -> str:
    """The least favourable of several verdicts."""
    return min(vs, key=lambda v: next((i for i, o in enumerate(_ORDER) if v.startswith(o)), 0))


def ok(v: str) -> bool:
    """A verdict that counts as reproducing the claim: reproduced or better, and no qualifier after a ';' that says not."""
    head, *rest = v.split(";")
    return head.startswith(("reproduced", "better")) and not any("not " in r for r in rest)


@dataclass
class Claim:
    """One claim: where it is, the paper's figure and statistic, and how to compute ours from a column's bags."""

    section: str  # "position" | "attitude" | "helix": which scenario's runs
    claim: str
    paper: str
    statistic: str
    compute: Callable[[Getter], tuple[str, str]]  # -> (text, verdict)


def _get(m: Metrics | None, k: str) -> float:
    return math.nan if m is None else m.get(k, math.nan)


def _axes(pair: str, keys: list[str], papers: tuple[float, ...] | None = None, nd: int = 2, rule=verdict) -> Callable[[Getter], tuple[str, str]]:  # noqa: ANN001
    def f(g: Getter) -> tuple[str, str]:
        m = g(pair)
        vals = [_get(m, k) for k in keys]
        text = " / ".join(fmt(v, nd) for v in vals)
        if papers is None:
            return text, ""
        return text, worst([rule(v, p) for v, p in zip(vals, papers)])

    return f


def _settle(m: Metrics | None) -> float:
    return max(_get(m, f"att_settle_{a}_s") for a in RPY)


def _over(m: Metrics | None) -> float:
    return max(_get(m, f"att_overshoot_{a}_pct") for a in RPY)


def _kstop(m: Metrics | None) -> float:
    return max(_get(m, f"k1_stop_{a}_s") for a in RPY)


def _pos_after(m: Metrics | None) -> float:
    return max(_get(m, f"pos_max_{a}") for a in XYZ)
