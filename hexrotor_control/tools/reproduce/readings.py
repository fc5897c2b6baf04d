"""The readings the paper's text leaves open, each measured: the runs they need (:func:`job_specs`) and the report's table of them (:func:`readings_table`).

A *reading* is one way to read a passage the text leaves open (``docs/controllers.md``,
``docs/scenarios.md``, ``docs/metrics.md``). Three kinds:

* a *run* reading changes what is flown: a law parameter (eq. 20's ``d_hat_dot = k sgn(S)``:
  ``ta_smrc.adaptation: sign``) or a scenario variant (the step of §4.1 as 6 deg per axis:
  ``attitude_6deg``; eq. 2's ``d_v / m``: ``disturbance.divide_by_mass``);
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

from hexrotor_control.tools.reproduce.claim_rules import PAIRS, PROP, Claim, Getter, Metrics, ok
from hexrotor_control.tools.reproduce.claims import _cell, _reading, claims
from hexrotor_sim.paper_statistics import WHISKER_WINDOWS, window_suffix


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
    "attitude": (RunReading("step_6deg", "the §4.1 step as 6 deg per axis", scenario=True),),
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


def _window(w: tuple[float, float]) -> StatisticReading:
    suffix, span = window_suffix(w), f"{w[0]:g}-{w[1]:g} s"
    return StatisticReading(f"whiskers over {span}", f"whisker ends, 1.5 IQR, {span}", lambda k: k + suffix if "_whisker_" in k else k)


MAX_AFTER = StatisticReading("maximum as max |e| after 2 s", "max |e| after the 2 s transient", lambda k: k.replace("pos_whisker_hi_", "pos_max_"))


def statistics(c: Claim) -> list[StatisticReading]:
    """The claim's statistic as the claims table reads it, then the other readings of it."""
    out = [StatisticReading(None, c.statistic, lambda k: k)]
    if "whisker" in c.statistic:
        out += [_window(w) for w in WHISKER_WINDOWS]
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
            found, verdicts = [], []
            for stat in statistics(c):
                for section_model in (False, True):
                    for readings in subsets(section):
                        _, good, v = _score(c, results, status, section, readings, section_model, stat)
                        verdicts.append(v)
                        if good:
                            names = [r.name for r in readings] + ([SECTION_MODEL] if section_model else []) + ([stat.name] if stat.name else [])
                            found.append(names)
            if found:
                best = min(found, key=len)
                out.append((c.claim, "{" + ", ".join(best) + "}" if best else "{} (no reading needed)"))
            else:
                out.append((c.claim, "none: " + why_none(c, verdicts)))
    return out


def why_none(c: Claim, verdicts: list[str]) -> str:
    """Why no combination reproduces a claim, from what every combination gave."""
    heads = [v.split(";")[0] for v in verdicts]
    n = len(verdicts)
    if all(h.startswith("not comparable") for h in heads):
        return f"not comparable in any of the {n} combinations ({heads[0].removeprefix('not comparable').strip(' ()')})"
    quals = sorted({q.strip() for v in verdicts for q in v.split(";")[1:] if "not " in q})
    if quals and all(h.startswith(("reproduced", "better")) for h in heads if not h.startswith("not comparable")):
        return f"the figures reach the paper's but {', '.join(quals)} in every combination"
    return f"no combination of the {n} measured (run readings x models x statistics) is within the verdict rule"


def pitch_range_recheck(results: Mapping[str, Metrics], status: Mapping[str, str] | None = None) -> str:
    """Which step, model and whisker span give GA-STSMC's printed pitch whisker range (-1.03 .. 0.1 deg), each end within a factor 1.25."""
    from hexrotor_control.tools.reproduce.claim_rules import close, fmt

    status = status or {}
    fits, lows = [], []
    for readings in subsets("attitude"):
        step = "6 deg" if any(r.key == "step_6deg" for r in readings) else "30 deg"
        for section_model in (False, True):
            name = job_name("attitude", readings, section_model, PROP)
            m = results.get(name)
            if m is None or status.get(name, "ok") != "ok":
                continue
            for w in (None, *WHISKER_WINDOWS):
                suffix = "" if w is None else window_suffix(w)
                lo, hi = m.get(f"att_whisker_lo_pitch_deg{suffix}", math.nan), m.get(f"att_whisker_hi_pitch_deg{suffix}", math.nan)
                where = f"{step} step, {SECTION_MODEL if section_model else 'truthful'}, {'whole run' if w is None else f'{w[0]:g}-{w[1]:g} s'}"
                lows.append((abs(lo + 1.03) if math.isfinite(lo) else math.inf, where, lo, hi))
                if close(lo, -1.03) == "reproduced":
                    fits.append(f"{where} ({fmt(lo)} .. {fmt(hi)}{'' if close(hi, 0.1) == 'reproduced' else ', upper end off'})")
    if not lows:
        return "The pitch whisker range: no attitude run to read."
    if fits:
        return "GA-STSMC's printed pitch whisker range -1.03 .. 0.1 deg: the lower end is within a factor 1.25 on " + "; ".join(fits) + "."
    _, where, lo, hi = min(lows)
    return (
        "GA-STSMC's printed pitch whisker range -1.03 .. 0.1 deg: no step, model and span measured gives the lower end"
        f" within a factor 1.25; the nearest is {where} ({fmt(lo)} .. {fmt(hi)})."
    )
