"""The readings the paper's text leaves open, each measured: the runs they need (:func:`job_specs`) and the report's table of them (:func:`readings_table`).

A *reading* is one way to read a passage the text leaves open (``docs/controllers.md``,
``docs/scenarios.md``, ``docs/metrics.md``). Three kinds:

* a *run* reading changes what is flown: a law parameter (eq. 20's ``d_hat_dot = k sgn(S)``:
  ``ta_smrc.adaptation: sign``; R ~ I in the attitude laws: ``kinematics: body_rates``; scalar
  adaptive gains on ``||s||``: ``ga_stsmc.adaptive_gains: scalar``) or a scenario variant (the
  step of §4.1 as 6 deg per axis: ``attitude_6deg``; eq. 2's ``d_v / m``: ``disturbance.divide_by_mass``);
* the *model* reading flies the paper's section model instead of the truthful plant
  (``position_point_mass`` with the attitude calculation's limits off, ``attitude_rotational_only``);
* a *statistic* reading scores the same bags another way (§4.2's "maximum" as max ``|e|`` after
  the transient; the box plots' whiskers over another span, :data:`~hexrotor_sim.paper_statistics.WHISKER_WINDOWS`).

Every combination of a section's run readings is flown on both models with Table 3
(``paper``), each pair through the graph and scored from its bag; :func:`readings_table`
scores every claim with a figure on every combination and statistic, and :func:`smallest_sets`
names, per claim, the smallest set of readings that reproduces it, or why none does.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from itertools import combinations
from pathlib import Path

import numpy as np

from hexrotor_control.tools.reproduce.claim_rules import PAIRS, PROP, Claim, Getter, Metrics, ok
from hexrotor_control.tools.reproduce.claims import _cell, _reading, claims
from hexrotor_sim.paper_statistics import WHISKER_WINDOWS, box_whiskers, window_suffix


@dataclass(frozen=True)
class RunReading:
    """A reading that changes what is flown: parameters of the laws of ``pair`` (None: every pair) or a scenario variant."""

    key: str
    name: str
    parameters: Mapping[str, Mapping[str, object]] = field(default_factory=dict)
    pair: str | None = None  # the pair whose law the parameters belong to
    scenario: bool = False  # a scenario variant (:data:`SCENARIOS` names the files)


#: each section's run readings, in the order their combinations are listed
RUN_READINGS: dict[str, tuple[RunReading, ...]] = {
    "position": (
        RunReading("sign", "eq. 20 as d_hat_dot = k sgn(S)", {"position_node": {"ta_smrc.adaptation": "sign"}}, PROP),
        RunReading("dv_force", "eq. 2's d_v / m (d_v a force)", scenario=True),
    ),
    "attitude": (
        RunReading("step_6deg", "the §4.1 step as 6 deg per axis", scenario=True),
        RunReading("r_identity", "R ~ I in the attitude laws", {"attitude_node": {f"{law}.kinematics": "body_rates" for law in ("ga_stsmc", "smc", "pid")}}),
        RunReading("scalar_gains", "scalar adaptive gains on ||s||", {"attitude_node": {"ga_stsmc.adaptive_gains": "scalar"}}, PROP),
    ),
}
#: the model reading: the section model's parameters (the scenario is in :data:`SCENARIOS`)
SECTION_MODEL = "section model"
SECTION_PARAMETERS = {"position": {"position_node": {"limits.enabled": False}}, "attitude": {}}
#: the scenario file of a section, its scenario readings and the model (True: the section model)
SCENARIOS: dict[tuple[str, frozenset[str], bool], str] = {
    ("position", frozenset(), False): "position",
    ("position", frozenset(), True): "position_point_mass",
    ("position", frozenset({"dv_force"}), False): "position_dv_force",
    ("position", frozenset({"dv_force"}), True): "position_point_mass_dv_force",
    ("attitude", frozenset(), False): "attitude",
    ("attitude", frozenset(), True): "attitude_rotational_only",
    ("attitude", frozenset({"step_6deg"}), False): "attitude_6deg",
    ("attitude", frozenset({"step_6deg"}), True): "attitude_rotational_only_6deg",
}


def subsets(section: str) -> list[tuple[RunReading, ...]]:
    """Every combination of a section's run readings, smallest first (the table's columns)."""
    rs = RUN_READINGS[section]
    return [c for n in range(len(rs) + 1) for c in combinations(rs, n)]


def _applied(readings: tuple[RunReading, ...], pair: str) -> tuple[RunReading, ...]:
    """The readings that change ``pair``'s run (a law parameter changes only its own pair's)."""
    return tuple(r for r in readings if r.scenario or r.pair in (None, pair))


def job_name(section: str, readings: tuple[RunReading, ...], section_model: bool, pair: str) -> str:
    """The job whose bag a combination reads for a pair: the claims' own runs where no run reading applies."""
    applied = _applied(readings, pair)
    if not applied:
        return f"{'section' if section_model else 'paper'}__{section}__{pair}"
    scenario = SCENARIOS[(section, frozenset(r.key for r in applied if r.scenario), section_model)]
    laws = "+".join(r.key for r in applied if not r.scenario) or "none"
    return f"reading__{scenario}__{laws}__{pair}"


def job_specs() -> list[tuple[str, str, str | None, str, dict[str, dict[str, object]], str]]:
    """The runs the readings need beyond the claims' own: ``(name, scenario, position law, attitude law, parameters, label)``, each once."""
    out, seen = [], set()
    for section in RUN_READINGS:
        for readings in subsets(section):
            for section_model in (False, True):
                for pair, pc, ac in PAIRS:
                    name = job_name(section, readings, section_model, pair)
                    if not name.startswith("reading__") or name in seen:
                        continue
                    seen.add(name)
                    applied = _applied(readings, pair)
                    params: dict[str, dict[str, object]] = {k: dict(v) for k, v in SECTION_PARAMETERS[section].items()} if section_model else {}
                    for r in applied:
                        for node, values in r.parameters.items():
                            params.setdefault(node, {}).update(values)
                    scenario = SCENARIOS[(section, frozenset(r.key for r in applied if r.scenario), section_model)]
                    label = f"{pc}+{ac}, " + ", ".join(r.name for r in applied)
                    out.append((name, scenario, None if section == "attitude" else pc, ac, params, label))
    return out


# ------------------------------------------------------------------ statistic readings
@dataclass(frozen=True)
class StatisticReading:
    """A reading of a claim's statistic: the metric keys it reads instead (``remap``); ``name`` None is the claims table's own."""

    name: str | None
    statistic: str
    remap: Callable[[str], str]


def _window(c: Claim, w: tuple[float, float]) -> StatisticReading:
    suffix, span = window_suffix(w), f"{w[0]:g}-{w[1]:g} s"
    return StatisticReading(f"whiskers over {span}", c.statistic.replace("whole run", span), lambda k: k + suffix if "_whisker_" in k else k)


MAX_AFTER = StatisticReading("maximum as max |e| after 2 s", "max |e| after the 2 s transient", lambda k: k.replace("pos_whisker_hi_", "pos_max_"))


def statistics(c: Claim) -> list[StatisticReading]:
    """The claim's statistic as the claims table reads it, then the other readings of it."""
    out = [StatisticReading(None, c.statistic, lambda k: k)]
    if "whisker" in c.statistic:
        out += [_window(c, w) for w in WHISKER_WINDOWS]
    if c.claim.startswith("§4.2 box-plot maximum"):
        out.append(MAX_AFTER)
    return out


def _remapped(g: Getter, remap: Callable[[str], str]) -> Getter:
    def h(pair: str) -> Metrics | None:
        m = g(pair)
        return None if m is None else {k: m.get(remap(k), math.nan) for k in m}

    return h


# ------------------------------------------------------------------ the table
def _legend(section: str) -> str:
    cols = [" + ".join(r.name for r in rs) or "none (Table 3, `paper`)" for rs in subsets(section)]
    return "; ".join(f"({i}) {c}" for i, c in enumerate(cols))


def _score(c: Claim, results: Mapping[str, Metrics], status: Mapping[str, str], section: str, readings, section_model: bool, stat: StatisticReading):  # noqa: ANN001, ANN202
    g, bad = _reading(results, status, lambda pair: job_name(section, readings, section_model, pair))
    text, v = c.compute(_remapped(g, stat.remap))
    return _cell(f"{text} ({v.split(';')[0].split(' (')[0]})" if v else text, bad), bool(v) and ok(v) and not bad, v


def readings_table(results: Mapping[str, Metrics], status: Mapping[str, str] | None = None) -> tuple[list[str], list[list[str]]]:
    """Header and rows: each §4.2-4.3 claim with a figure, per statistic reading and model, on every combination of run readings."""
    status = status or {}
    width = max(len(subsets(s)) for s in RUN_READINGS)
    header = ["claim", "paper", "statistic", "model", *(f"({i})" for i in range(width)), "first column that reproduces it"]
    rows = []
    for section in RUN_READINGS:
        rows.append([f"**{section} scenario**, Table 3, run readings: {_legend(section)}", *([""] * (width + 4))])
        cols = subsets(section)
        for c in claims():
            if c.section != section or c.paper == "-":
                continue
            first_row = True
            for stat in statistics(c):
                for section_model in (False, True):
                    cells, first = [], None
                    for i, readings in enumerate(cols):
                        text, good, _ = _score(c, results, status, section, readings, section_model, stat)
                        cells.append(text)
                        if good and first is None:
                            first = i
                    model = SECTION_MODEL if section_model else "truthful"
                    head = [c.claim, c.paper] if first_row else ["", ""]
                    rows.append([*head, stat.statistic, model, *cells, *([""] * (width - len(cells))), "-" if first is None else f"({first})"])
                    first_row = False
    return header, rows


def smallest_sets(results: Mapping[str, Metrics], status: Mapping[str, str] | None = None) -> list[tuple[str, str]]:
    """Per §4.2-4.3 claim with a figure: the smallest set of readings that reproduces it (``{}`` none needed), or why none does."""
    status = status or {}
    out = []
    for section in RUN_READINGS:
        for c in claims():
            if c.section != section or c.paper == "-":
                continue
            found, tried = [], []
            for stat in statistics(c):
                for section_model in (False, True):
                    for readings in subsets(section):
                        text, good, v = _score(c, results, status, section, readings, section_model, stat)
                        names = [r.name for r in readings] + ([SECTION_MODEL] if section_model else []) + ([stat.name] if stat.name else [])
                        tried.append((v, text, names))
                        if good:
                            found.append(names)
            if found:
                best = min(found, key=len)
                out.append((c.claim, "{" + ", ".join(best) + "}" if best else "{} (no reading needed)"))
            else:
                out.append((c.claim, "none: " + why_none(c, tried)))
    return out


def _distance(v: str) -> float:
    """How far a verdict is from reproducing: its ratio (``worse (2.0x)``), a percentage over 2 % (``worse (13 %)``), else infinite."""
    head = v.split(";")[0]
    for close_, scale in (("x)", 1.0), (" %)", 0.01)):
        if head.endswith(close_) and "(" in head:
            try:
                return float(head.rsplit("(", 1)[1].removesuffix(close_)) * scale
            except ValueError:
                return math.inf
    return math.inf


def why_none(c: Claim, tried: list[tuple[str, str, list[str]]]) -> str:
    """Why no combination reproduces a claim: what every combination gave ``(verdict, text, readings)``, the nearest named."""
    heads = [v.split(";")[0] for v, _, _ in tried]
    if all(h.startswith("not comparable") for h in heads):
        return f"not comparable in any of the {len(tried)} combinations ({heads[0].removeprefix('not comparable').strip(' ()')})"
    quals = sorted({q.strip() for v, _, _ in tried for q in v.split(";")[1:] if "not " in q})
    why = f"no combination of the {len(tried)} measured (run readings x models x statistics) is within the verdict rule"
    if quals:
        why += f" ({', '.join(quals)} in some)"
    v, text, names = min(tried, key=lambda x: _distance(x[0]))
    if math.isfinite(_distance(v)):
        why += f"; the nearest: {{{', '.join(names)}}}, {text}"
    if c.claim == "§4.3 GA-STSMC settles within 1 s":
        why += "; " + settling_bound()
    return why


def settling_bound() -> str:
    """The printed surface's own limit on the settling time: reach ``s = 0`` from rest at the rotors' largest angular acceleration, then ``e^(-c3 t)``.

    Per axis, the largest angular acceleration the rotors give at hover thrust with the other
    two torques zero (a linear programme over the squared rotor speeds, the nominal airframe),
    and ``c3`` of the ``paper`` preset; for each step, the time to 2 % of it.
    """
    from scipy.optimize import linprog

    from hexrotor_control.laws.params import load_ros_params, preset_paths
    from hexrotor_sim.plant.vehicle import nominal_airframe

    af = nominal_airframe()
    m, w2 = af.allocation_matrix, af.rotor_speed_max**2
    c3 = load_ros_params(preset_paths("paper"), "attitude_node")["ga_stsmc"]["c3"]
    parts, slowest = [], 0.0
    for step, e0 in (("30 deg", math.pi / 6), ("6 deg", math.pi / 30)):
        times = []
        for ax in range(3):
            others = [r for r in (1, 2, 3) if r != ax + 1]
            lp = linprog(-m[ax + 1], A_eq=m[[0, *others]], b_eq=[af.mass * af.gravity, 0.0, 0.0], bounds=[(0.0, w2)] * 6)
            alpha, c = -lp.fun / af.inertia[ax], float(c3[ax])
            t_r = (-alpha + math.sqrt(alpha * alpha + 2.0 * c * c * alpha * e0)) / (c * alpha)  # alpha t + c alpha t^2 / 2 = c e0
            e_r = e0 - 0.5 * alpha * t_r * t_r
            times.append(t_r + max(0.0, math.log(e_r / (0.02 * e0))) / c)
        parts.append(f"{step} {' / '.join(f'{x:.2f}' for x in times)} s")
        slowest = max(slowest, *times)
    verb = "does not forbid 1 s" if slowest < 1.0 else "forbids 1 s"
    return (
        f"the printed surface's own limit {verb}: reaching s = 0 from rest at the rotors' largest angular acceleration,"
        f" then e^(-c3 t) on it, settles roll / pitch / yaw in {'; '.join(parts)}"
    )


#: the spans 0-T (s) the pitch recheck scans: every 50 ms up to the end of the run
SPAN_STEP = 0.05
#: the printed pitch whisker ranges, GA-STSMC and SMC (deg)
PRINTED_PITCH = ((-1.03, 0.1), (-1.7, 1.02))

#: the pitch error of a job's run, ``(t, e_pitch in deg)``, or None when it was not flown
PitchSeries = Callable[[str], "tuple[np.ndarray, np.ndarray] | None"]


def pitch_series_from_bags(bags: Mapping[str, str]) -> PitchSeries:
    """:data:`PitchSeries` read from each job's bag (a job name -> its bag directory)."""

    def f(name: str) -> tuple[np.ndarray, np.ndarray] | None:
        from hexrotor_control.tools.analysis.bag_metrics import read_bag

        if name not in bags or not (Path(bags[name]) / "metadata.yaml").exists():
            return None
        series = read_bag(bags[name]).series
        return series["t"], np.degrees(series["att_error"][:, 1])

    return f


def span_whiskers(t: np.ndarray, e: np.ndarray, step: float = SPAN_STEP) -> list[tuple[float, float, float]]:
    """``(T, lower, upper)``: the whisker ends over the samples ``0 <= t <= T``, for ``T`` every ``step`` to the run's end."""
    ok_ = np.isfinite(e)
    t, e = t[ok_], e[ok_]
    out = []
    for k in range(1, int(math.floor(t[-1] / step + 1e-9)) + 1):
        sel = e[t <= k * step + 1e-9]
        if len(sel) >= 4:
            out.append((k * step, *box_whiskers(sel)))
    return out


def pitch_range_recheck(series: PitchSeries, status: Mapping[str, str] | None = None) -> str:
    """Over which spans 0-T each step and model give GA-STSMC's printed pitch whisker range (lower end within a factor 1.25), and SMC's there."""
    from hexrotor_control.tools.reproduce.claim_rules import SMC, close, fmt

    status = status or {}
    (ga_lo, ga_hi), (smc_lo, smc_hi) = PRINTED_PITCH
    lines = []
    for readings in subsets("attitude"):
        step = "6 deg" if any(r.key == "step_6deg" for r in readings) else "30 deg"
        laws = "".join(f", {r.name}" for r in readings if not r.scenario)
        for section_model in (False, True):
            where = f"{step} step{laws}, {SECTION_MODEL if section_model else 'truthful plant'}"
            names = [job_name("attitude", readings, section_model, pair) for pair in (PROP, SMC)]
            runs = [None if status.get(n, "ok") != "ok" else series(n) for n in names]
            if runs[0] is None:
                continue
            scan = span_whiskers(*runs[0])
            fit = [x for x in scan if close(x[1], ga_lo) == "reproduced"]
            if not fit:
                T, lo, hi = min(scan, key=lambda x: abs(x[1] - ga_lo))
                lines.append(f"* {where}: no span 0-T gives it; the nearest, 0-{T:.2f} s: {fmt(lo)} .. {fmt(hi)}")
                continue
            T, lo, hi = min(fit, key=lambda x: abs(x[1] - ga_lo))
            text = f"* {where}: over 0-T s with T in {fit[0][0]:.2f}-{fit[-1][0]:.2f} s; at T = {T:.2f} s GA-STSMC {fmt(lo)} .. {fmt(hi)}"
            if runs[1] is not None:
                t, e = runs[1]
                slo, shi = box_whiskers(e[np.isfinite(e) & (t <= T + 1e-9)])
                narrower = (1.0 - (hi - lo) / (shi - slo)) * 100.0 if shi > slo else math.nan
                text += f", SMC {fmt(slo)} .. {fmt(shi)} (printed {smc_lo} .. {smc_hi}), {fmt(narrower, 0)} % narrower"
            lines.append(text)
    head = (
        f"GA-STSMC's printed pitch whisker range {ga_lo} .. {ga_hi} deg, rechecked over every span 0-T of the run"
        f" (T every {SPAN_STEP * 1000:.0f} ms; the lower end within a factor 1.25), from the bags:"
    )
    return "\n".join([head, "", *lines]) if lines else "The pitch whisker range: no attitude run to read."
