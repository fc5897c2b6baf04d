"""The reproduction's runs and report: the claims of the paper against ours, ablations, robustness -> ``docs/results.md``.

The jobs are flown by :mod:`hexrotor_control.tools.reproduce`.
"""

from __future__ import annotations

import math
import os
import platform
from dataclasses import dataclass, field
from pathlib import Path

PAIRS = (("ta_smrc", "ga_stsmc"), ("smc", "smc"), ("pid", "pid"))
SCENARIOS = ("position", "attitude", "helix")
ROBUSTNESS = (
    "helix",
    "helix_mass_plus20",
    "helix_mass_minus20",
    "helix_inertia_plus30",
    "helix_inertia_minus30",
    "helix_motor_lag",
    "helix_noise",
    "helix_wind_gusts",
    "helix_rotor1_fail_realloc",
    "helix_rotor1_fail_no_realloc",
)


@dataclass
class Job:
    """One recorded run."""

    name: str
    group: str
    scenario: str
    preset: str
    position_controller: str | None
    attitude_controller: str
    parameters: dict[str, dict[str, object]] = field(default_factory=dict)
    label: str = ""


@dataclass
class Outcome:
    """What a job produced."""

    job: Job
    status: str
    metrics: dict[str, float]
    bag: str
    traffic_ok: bool
    seconds: float


# ------------------------------------------------------------------ claims
def _fmt(v: float | None, unit: str = "", nd: int = 2) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "n/a"
    return f"{v:.{nd}f}{unit}"


def verdict(ours: float, paper: float, lower_is_better: bool = True) -> str:
    """Rule: ratio ours/paper <= 0.8 better, <= 1.25 reproduced, else worse (by the ratio)."""
    if ours is None or math.isnan(ours):
        return "not comparable (no value)"
    r = ours / paper if paper else math.inf
    if not lower_is_better:
        r = 1.0 / r if r else math.inf
    if r <= 0.8:
        return "better"
    if r <= 1.25:
        return "reproduced"
    return f"worse ({r:.1f}x)"


def claims(res: dict[str, Outcome]) -> list[tuple[str, str, str, str, str]]:
    """Rows: claim, paper, ours (paper preset), ours (bounded preset), verdict (bounded) with reason."""

    def m(preset: str, sc: str, pair: str) -> dict[str, float]:
        return res[f"{preset}__{sc}__{pair}"].metrics

    rows = []
    prop, smc, pid = "ta_smrc_ga_stsmc", "smc_smc", "pid_pid"

    def triple(preset: str, sc: str, pair: str, keys: tuple[str, ...], nd: int = 2) -> str:
        return " / ".join(_fmt(m(preset, sc, pair).get(k), nd=nd) for k in keys)

    def worst(vs: list[str]) -> str:
        order = ("worse", "not comparable", "reproduced", "better")
        return min(vs, key=lambda v: next(i for i, o in enumerate(order) if v.startswith(o)))

    keys = ("pos_max_x", "pos_max_y", "pos_max_z")
    for pair, paper, name in ((prop, (0.12, 0.26, 0.10), "TA-SMRC+GA-STSMC"), (pid, (1.21, 1.18, 0.65), "PID")):
        v = [verdict(m("bounded", "position", pair)[k], p) for k, p in zip(keys, paper)]
        rows.append(
            (
                f"position scenario, max error x/y/z after 2 s (m), {name}",
                " / ".join(map(str, paper)),
                triple("paper", "position", pair, keys),
                triple("bounded", "position", pair, keys),
                worst(v),
            )
        )
    rk = ("pos_rise_x_s", "pos_rise_y_s")
    rows.append(
        (
            "position scenario, rise time x / y (s), SMC (paper: TA-SMRC faster)",
            "1.25 / 2.91",
            triple("paper", "position", smc, rk),
            triple("bounded", "position", smc, rk) + f"; TA-SMRC {triple('bounded', 'position', prop, rk)}",
            "faster than SMC" if all(m("bounded", "position", prop)[k] < m("bounded", "position", smc)[k] for k in rk) else "TA-SMRC not faster than SMC",
        )
    )

    def att(preset: str, pair: str) -> dict[str, float]:
        return m(preset, "attitude", pair)

    def settle(x: dict[str, float]) -> float:
        return max(x[f"att_settle_{a}_s"] for a in ("roll", "pitch", "yaw"))

    def over(x: dict[str, float]) -> float:
        return max(x[f"att_overshoot_{a}_pct"] for a in ("roll", "pitch", "yaw"))

    def kstop(x: dict[str, float]) -> float:
        return max(x.get(f"k1_stop_{a}_s", math.nan) for a in ("roll", "pitch", "yaw"))

    for preset_vals in ((att("paper", prop), att("bounded", prop)),):
        p_, b_ = preset_vals
        rows.append(("attitude scenario: settling time, 2 % band, slowest axis (s)", "< 1", _fmt(settle(p_)), _fmt(settle(b_)), verdict(settle(b_), 1.0)))
        rows.append(
            (
                "attitude scenario: overshoot, largest axis (%)",
                "0 (none)",
                _fmt(over(p_), nd=1),
                _fmt(over(b_), nd=1),
                "reproduced" if over(b_) < 2 else f"worse ({over(b_):.0f} % overshoot)",
            )
        )
        rows.append(("attitude scenario: k1 stops growing (s), last axis", "~0.65", _fmt(kstop(p_)), _fmt(kstop(b_)), verdict(kstop(b_), 0.65)))
    for other, paper in ((smc, 48.0), (pid, 60.0)):
        vals = []
        for preset in ("paper", "bounded"):
            a, b = settle(att(preset, prop)), settle(att(preset, other))
            vals.append((b - a) / b * 100 if b and not math.isnan(b) and not math.isnan(a) else math.nan)
        name = "SMC" if other == smc else "PID"
        v = (
            "reproduced"
            if not math.isnan(vals[1]) and abs(vals[1] - paper) <= 15
            else ("not comparable (baseline never settles)" if math.isnan(vals[1]) else "different")
        )
        rows.append((f"attitude settling-time improvement vs {name} (%)", f"{paper:.0f}", _fmt(vals[0], nd=0), _fmt(vals[1], nd=0), v))
    hx = ("pos_max_x", "pos_max_y", "pos_max_z")
    hb = max(m("bounded", "helix", prop)[k] for k in hx)
    hp = max(m("paper", "helix", prop)[k] for k in hx)
    rows.append(("helix: steady-state position error after 2 s, proposed (m)", "within 0.05", _fmt(hp, nd=3), _fmt(hb, nd=3), verdict(hb, 0.05)))
    for pair, paper, name in ((prop, 0.1, "proposed"), (pid, 0.4, "PID")):
        rows.append(
            (
                f"helix: attitude error roll/pitch after 2 s, {name} (deg)",
                f"within {paper}",
                _fmt(m("paper", "helix", pair)["att_max_deg"], nd=3),
                _fmt(m("bounded", "helix", pair)["att_max_deg"], nd=3),
                verdict(m("bounded", "helix", pair)["att_max_deg"], paper),
            )
        )
    rows.append(
        (
            "helix: PID max error x / z after 2 s (m)",
            "0.23 / 0.25",
            triple("paper", "helix", pid, ("pos_max_x", "pos_max_z"), 3),
            triple("bounded", "helix", pid, ("pos_max_x", "pos_max_z"), 3),
            worst([verdict(m("bounded", "helix", pid)["pos_max_x"], 0.23), verdict(m("bounded", "helix", pid)["pos_max_z"], 0.25)]),
        )
    )
    pk = ("pos_input_peak_x", "pos_input_peak_y", "pos_input_peak_z")
    rows.append(
        (
            "helix: peak position input x/y/z (m/s^2), time of x peak",
            "14.6 / 23.8 / 5.2 at 0.23 s",
            triple("paper", "helix", prop, pk, 1) + f" at {_fmt(m('paper', 'helix', prop)['pos_input_peak_x_t'])} s",
            triple("bounded", "helix", prop, pk, 1) + f" at {_fmt(m('bounded', 'helix', prop)['pos_input_peak_x_t'])} s",
            "not comparable: the paper's helix is not given; the peak is set by the start mismatch",
        )
    )
    ak = ("att_input_peak_roll", "att_input_peak_pitch", "att_input_peak_yaw")
    rows.append(
        (
            "helix: peak attitude input roll/pitch/yaw (rad/s^2), time of roll peak",
            "0.68 / 0.55 / 0.37 at 0.21 s",
            triple("paper", "helix", prop, ak) + f" at {_fmt(m('paper', 'helix', prop)['att_input_peak_roll_t'])} s",
            triple("bounded", "helix", prop, ak) + f" at {_fmt(m('bounded', 'helix', prop)['att_input_peak_roll_t'])} s",
            "not comparable: same reason; ours include the disturbance rejection d_w",
        )
    )
    st = ("pos_settle_x_s", "pos_settle_y_s", "pos_settle_z_s")
    sb, sp = max(m("bounded", "helix", prop)[k] for k in st), max(m("paper", "helix", prop)[k] for k in st)
    rows.append(("abstract: stable (error stays within 0.05 m) after (s)", "0.15", _fmt(sp), _fmt(sb), verdict(sb, 0.15)))
    rows.append(
        (
            "abstract: max errors after 2 s, position (m) / attitude (deg)",
            "0.05 / 0.15",
            f"{_fmt(hp, nd=3)} / {_fmt(m('paper', 'helix', prop)['att_max_deg'], nd=3)}",
            f"{_fmt(hb, nd=3)} / {_fmt(m('bounded', 'helix', prop)['att_max_deg'], nd=3)}",
            worst([verdict(hb, 0.05), verdict(m("bounded", "helix", prop)["att_max_deg"], 0.15)]),
        )
    )
    return rows


# ------------------------------------------------------------------ report
def _table(header: list[str], rows: list[list[str]]) -> str:
    return "\n".join(["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + ["| " + " | ".join(r) + " |" for r in rows])


def _m(o: Outcome, key: str, nd: int = 3) -> str:
    return _fmt(o.metrics.get(key), nd=nd)


def _pos_max(o: Outcome) -> float:
    return max(o.metrics.get(k, math.nan) for k in ("pos_max_x", "pos_max_y", "pos_max_z"))


def report(outcomes: list[Outcome], out: Path, wall: float, figure_groups: dict[str, list[str]]) -> str:
    """The markdown report."""
    res = {o.job.name: o for o in outcomes}
    rel = out.name
    lines = [
        "# Reproducing Han et al. (Actuators 2025) through the node graph",
        "",
        f"Generated by `hexrotor-reproduce --out docs/{rel}`; do not edit. {len(outcomes)} runs, every one through the",
        "real nodes in lockstep (one process, EventsExecutor), recorded to a rosbag2 MCAP bag and scored from the bag.",
        f"Machine: {platform.platform()}, Python {platform.python_version()}, {os.cpu_count()} cores; wall time {wall / 60:.1f} min.",
        "",
        "Definitions: [`metrics.md`](metrics.md). Presets: [`controllers.md`](controllers.md): `paper` is Table 3 exactly as",
        "printed; `bounded` keeps every Table-3 gain and widens the C1 blends of TA-SMRC (singularity_eps 2 m, reaching_eps 5 m/s).",
        "Baseline gains are stated once in `hexrotor_control/config/paper.yaml`. Verdict rule, for lower-is-better figures:",
        "ours/paper <= 0.8 better, <= 1.25 reproduced, otherwise worse by the ratio; the verdict is for the `bounded` preset.",
        "",
        "## The paper's claims",
        "",
        _table(["claim", "paper", "ours, `paper` preset", "ours, `bounded` preset", "verdict"], [list(r) for r in claims(res)]),
        "",
        "Where ours is worse, what we think the cause is:",
        "",
        "* **Table 3 as printed does not converge on the helix or the position scenario** (`paper` column): TA-SMRC's local",
        "  gain near zero error (fractional powers with infinite slope) is far above what the Table-3 attitude loop and this",
        "  airframe's torque authority (about 37 rad/s^2) can follow; the cascade limit-cycles between the 35 deg tilt limits.",
        "  See [`controllers.md`](controllers.md) for the checks behind this.",
        "* **Position scenario errors** stay large for every pair: the reference starts 3-5 m away, the tilt limit (35 deg) caps",
        "  the horizontal acceleration at about 6.9 m/s^2, and `d_w = ln(1+t)` grows to 3 rad/s^2, beyond the attitude baselines'",
        "  switching gains. The paper's values imply no tilt or thrust limit.",
        "* **Attitude settling and overshoot**: GA-STSMC with k1(0) = 2, k2(0) = 5 reaches the 30 deg step slowly and overshoots",
        "  while k1 is still adapting; the gain stops later than 0.65 s because |s| stays above delta until the step is done.",
        "* **Helix attitude error**: ours is measured against the raw 50 Hz setpoint (the command filter's lag counts as error).",
        "* **Attitude settling vs SMC**: our SMC baseline (linear reaching 5 1/s plus switching 4 rad/s^2 on the same c3",
        "  surface) reaches the step faster than GA-STSMC with Table-3 k1(0), k2(0); the paper's SMC gains are not given, so",
        "  the improvement percentages depend on a baseline we had to choose. The PID baseline never enters the 2 % band",
        "  within 10 s against the growing ln(1+t) disturbance (no settling time, no percentage).",
        "* **Helix 'stable after'**: the helix reference starts at 0.5 m/s while the vehicle is at rest; TA-SMRC saturates the",
        "  tilt for the first tenths of a second, so the error enters the 0.05 m band later than the paper's 0.15 s.",
        "* **Rise time**: both SMC and TA-SMRC are limited by the 35 deg tilt limit on the 3-5 m initial error, so their rise",
        "  times are close; the paper's SMC values (1.25 / 2.91 s) suggest a slower SMC tuning than ours.",
        "",
    ]
    lines += ["## All scenario runs", ""]
    for preset in ("paper", "bounded"):
        rows = []
        for sc in SCENARIOS:
            for pc, ac in PAIRS:
                o = res[f"{preset}__{sc}__{pc}_{ac}"]
                if sc == "attitude":
                    rows.append(
                        [
                            sc,
                            "-",
                            ac,
                            o.status.split(":")[0],
                            "-",
                            "-",
                            "-",
                            _m(o, "att_max_roll_deg"),
                            _m(o, "att_max_yaw_deg"),
                            _fmt(max(o.metrics.get(f"att_settle_{a}_s", math.nan) for a in ("roll", "pitch", "yaw"))),
                            _m(o, "rotor_tv_rate", 0),
                        ]
                    )
                else:
                    rows.append(
                        [
                            sc,
                            pc,
                            ac,
                            o.status.split(":")[0],
                            _m(o, "pos_max_x"),
                            _m(o, "pos_max_y"),
                            _m(o, "pos_max_z"),
                            _m(o, "att_max_roll_deg"),
                            _m(o, "att_max_yaw_deg"),
                            "-",
                            _m(o, "rotor_tv_rate", 0),
                        ]
                    )
        lines += [
            f"### Preset `{preset}`",
            "",
            _table(
                [
                    "scenario",
                    "position",
                    "attitude",
                    "status",
                    "max ex (m)",
                    "max ey (m)",
                    "max ez (m)",
                    "max e_roll (deg)",
                    "max e_yaw (deg)",
                    "attitude settle (s)",
                    "rotor TV ((rad/s)/s)",
                ],
                rows,
            ),
            "",
        ]
    lines += ["## Figures (from the bags)", ""]
    for group, figs in figure_groups.items():
        lines += [f"### {group}", ""]
        if (out / group / "metrics.md").exists():
            lines += [f"Table: [`{rel}/{group}/metrics.md`]({rel}/{group}/metrics.md) (also `.csv`, `.json`).", ""]
        lines += [f"![{f}]({rel}/{group}/{f})" for f in figs]
        lines += [""]
    lines += ["## Ablations (preset `bounded`, TA-SMRC + GA-STSMC)", ""]
    rows = []
    for o in (x for x in outcomes if x.job.group == "ablation_adaptation"):
        rows.append(
            [o.job.scenario, o.job.label, o.status.split(":")[0], _fmt(_pos_max(o), nd=3), _m(o, "pos_rms_x"), _m(o, "att_max_deg"), _m(o, "rotor_tv_rate", 0)]
        )
    lines += [
        "### Adaptation on / off",
        "",
        _table(["scenario", "case", "status", "max pos error after 2 s (m)", "rms ex (m)", "max roll/pitch error (deg)", "rotor TV"], rows),
        "",
    ]
    for group, title in (
        ("ablation_singularity", "Width of the singularity blend (reaching_eps 5 m/s)"),
        ("ablation_reaching", "Width of the reaching-term blend (singularity_eps 2 m)"),
    ):
        rows = [
            [o.job.label, o.status.split(":")[0], _fmt(_pos_max(o), nd=3), _m(o, "att_max_deg"), _m(o, "rotor_tv_rate", 0)]
            for o in outcomes
            if o.job.group == group
        ]
        lines += [f"### {title}, helix", "", _table(["case", "status", "max pos error after 2 s (m)", "max roll/pitch error (deg)", "rotor TV"], rows), ""]
    rows = []
    for o in (x for x in outcomes if x.job.group == "ablation_delta"):
        k1 = max(o.metrics.get(f"k1_final_{a}", math.nan) for a in ("roll", "pitch", "yaw"))
        ks = max(o.metrics.get(f"k1_stop_{a}_s", math.nan) for a in ("roll", "pitch", "yaw"))
        err = _fmt(_pos_max(o), nd=3) if o.job.scenario == "helix" else "-"
        rows.append([o.job.scenario, o.job.label, o.status.split(":")[0], err, _m(o, "att_max_deg"), _fmt(k1), _fmt(ks), _m(o, "rotor_tv_rate", 0)])
    lines += [
        "### delta of the gain law",
        "",
        _table(["scenario", "case", "status", "max pos error (m)", "max roll/pitch error (deg)", "largest final k1", "k1 stops (s)", "rotor TV"], rows),
        "",
    ]
    lines += [
        "## Robustness beyond the paper (preset `bounded`; scenario files in `hexrotor_sim/scenarios/robustness/`)",
        "",
        "Errors after each scenario's transient: 2 s, and 7 s for the rotor-failure cases (failure at t = 5 s).",
        "",
    ]
    rows = []
    for o in (x for x in outcomes if x.job.group == "robustness"):
        rows.append(
            [
                o.job.scenario,
                o.job.label,
                o.status.split(":")[0] + (" (" + o.status.split(": ", 1)[1] + ")" if ":" in o.status else ""),
                _fmt(_pos_max(o), nd=3),
                _m(o, "pos_rms_x"),
                _m(o, "att_max_deg"),
                _m(o, "rotor_tv_rate", 0),
            ]
        )
    lines += [_table(["case", "pair", "status", "max pos error (m)", "rms ex (m)", "max roll/pitch error (deg)", "rotor TV"], rows), ""]
    bad = [o for o in outcomes if not o.traffic_ok]
    lines += [f"Every bag holds every published message: {'yes' if not bad else 'NO: ' + ', '.join(o.job.name for o in bad)}.", ""]
    return "\n".join(lines)
