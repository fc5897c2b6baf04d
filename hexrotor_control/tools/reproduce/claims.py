"""The paper's quantitative claims, each with its own statistic, against our bags.

:func:`claims_table` builds the report's claims table from scored bags (a job name -> its
metrics): one row per claim, in columns the paper; ours on the paper's section model with
Table 3 (§4.2: ``position_point_mass``, the position loop over an ideal attitude, limits of
the attitude calculation off as the paper states none; §4.3: ``attitude_rotational_only``,
eq. 6 with R ~ I; §4.4 flies the cascade, so the truthful plant); ours on the truthful plant
with ``paper`` (Table 3 as printed), ``bounded`` and, where the preset resolves for the pair,
``tuned``. :func:`needs_table` measures, for each claim, the model changes from the truthful
plant towards the section models, smallest first, and names the first that reproduces it.

Verdict rule (lower-is-better figures): ours / paper <= 0.8 better, <= 1.25 reproduced,
otherwise worse by the ratio (:func:`verdict`). Metric keys: ``docs/metrics.md``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping

from hexrotor_control.tools.reproduce.claim_rules import (
    MEDIAN_NEAR_ZERO,
    PAIR_NAMES,
    PID,
    PROP,
    RPY,
    SMC,
    XYZ,
    Claim,
    Getter,
    Metrics,
    _axes,
    _get,
    _kstop,
    _over,
    _pos_after,
    _settle,
    close,
    fmt,
    ok,
    verdict,
    worst,
)


def claims() -> list[Claim]:
    """Every quantitative claim of §4 and the abstract, in the paper's order."""
    out: list[Claim] = []
    wh = [f"pos_whisker_hi_{a}" for a in XYZ]
    out.append(
        Claim(
            "position",
            "§4.2 box-plot maximum error x / y / z (m), TA-SMRC",
            "0.12 / 0.26 / 0.1",
            "upper whisker end, 1.5 IQR, whole run",
            _axes(PROP, wh, (0.12, 0.26, 0.10)),
        )
    )
    out.append(
        Claim(
            "position",
            "§4.2 box-plot maximum error x / y / z (m), PID",
            "1.21 / 1.18 / 0.65",
            "upper whisker end, 1.5 IQR, whole run",
            _axes(PID, wh, (1.21, 1.18, 0.65)),
        )
    )

    for pair, name in ((PROP, "TA-SMRC"), (SMC, "SMC")):
        out.append(
            Claim(
                "position",
                f"§4.2 whisker range x / y / z (m), {name} (no figure printed; for reading the plots)",
                "-",
                "lower .. upper whisker end, whole run",
                lambda g, pair=pair: (" / ".join(f"{fmt(_get(g(pair), f'pos_whisker_lo_{a}'))}..{fmt(_get(g(pair), f'pos_whisker_hi_{a}'))}" for a in XYZ), ""),
            )
        )

    def medians(g: Getter) -> tuple[str, str]:
        parts, near = [], []
        for pair, name in ((SMC, "SMC"), (PROP, "TA-SMRC")):
            vals = [_get(g(pair), f"pos_median_{a}") for a in XYZ]
            parts.append(f"{name} " + " / ".join(fmt(v, 3) for v in vals))
            near += [abs(v) <= MEDIAN_NEAR_ZERO for v in vals if not math.isnan(v)]
        return "; ".join(parts), ("reproduced" if near and all(near) else "different (not all within 0.02 m)") if near else "not comparable (no value)"

    out.append(
        Claim(
            "position",
            "§4.2 medians near zero, SMC and TA-SMRC, x / y / z (m)",
            "≈ 0",
            f"median, whole run (near zero: |median| <= {MEDIAN_NEAR_ZERO} m)",
            medians,
        )
    )

    for key, where in (("pos_kurtosis", "whole run"), ("pos_kurtosis_after", "after the 2 s transient")):

        def kurt(g: Getter, key: str = key) -> tuple[str, str]:
            kp = [_get(g(PROP), f"{key}_{a}") for a in XYZ]
            ks = [_get(g(SMC), f"{key}_{a}") for a in XYZ]
            text = f"TA-SMRC {' / '.join(fmt(v) for v in kp)}; SMC {' / '.join(fmt(v) for v in ks)}"
            v = worst([close(x, 3.12) for x in kp] + [close(x, 2.78) for x in ks])
            higher = all(a > b for a, b in zip(kp, ks))
            return text, f"{v}; TA-SMRC {'above' if higher else 'not above'} SMC on every axis"

        out.append(
            Claim(
                "position",
                f"§4.2 kurtosis of the error, TA-SMRC vs SMC (x / y / z), {where}",
                "3.12 vs 2.78",
                f"Pearson kurtosis m4/m2^2 (normal = 3), {where}, per axis",
                kurt,
            )
        )
    out.append(
        Claim(
            "position",
            "§4.2 PID error 'up to ±0.8 m' on all three axes, x / y / z (m)",
            "0.8 / 0.8 / 0.8",
            "max |e| after the 2 s transient",
            _axes(PID, [f"pos_max_{a}" for a in XYZ], (0.8, 0.8, 0.8), rule=close),
        )
    )
    out.append(
        Claim(
            "position",
            "§4.2 PID tracking delay in z (s)",
            "0.33",
            "lag of the reference/response cross-correlation peak, after 2 s",
            _axes(PID, ["pos_delay_z_s"], (0.33,), 3, rule=close),
        )
    )

    def rise(g: Getter) -> tuple[str, str]:
        s = [_get(g(SMC), f"pos_rise_{a}_s") for a in ("x", "y")]
        p = [_get(g(PROP), f"pos_rise_{a}_s") for a in ("x", "y")]
        faster = all(a < b for a, b in zip(p, s))
        v = worst([close(s[0], 1.25), close(s[1], 2.91)])
        return f"SMC {fmt(s[0])} / {fmt(s[1])}; TA-SMRC {fmt(p[0])} / {fmt(p[1])}", f"{v}; TA-SMRC {'faster' if faster else 'not faster'}"

    out.append(Claim("position", "§4.2 SMC rise time x / y (s), TA-SMRC faster", "1.25 / 2.91", "10-90 % of the initial error", rise))
    # ------------------------------------------------------------------ §4.3
    out.append(
        Claim(
            "attitude",
            "§4.3 GA-STSMC settles within 1 s",
            "< 1",
            "2 % band of the step, slowest axis",
            lambda g: (fmt(_settle(g(PROP))), verdict(_settle(g(PROP)), 1.0)),
        )
    )
    out.append(
        Claim(
            "attitude",
            "§4.3 GA-STSMC without overshoot (%)",
            "0",
            "largest excursion past the step, largest axis",
            lambda g: (fmt(_over(g(PROP)), 1), "reproduced" if _over(g(PROP)) < 2.0 else f"worse ({fmt(_over(g(PROP)), 0)} %)"),
        )
    )
    out.append(
        Claim(
            "attitude",
            "§4.3 k1 stops growing at (s)",
            "≈ 0.65",
            "last increase of k1, last axis",
            lambda g: (fmt(_kstop(g(PROP))), verdict(_kstop(g(PROP)), 0.65)),
        )
    )
    for other, paper, name in ((SMC, 48.0, "SMC"), (PID, 60.0, "PID")):

        def imp(g: Getter, other: str = other, paper: float = paper) -> tuple[str, str]:
            sp, so = _settle(g(PROP)), _settle(g(other))
            v = (so - sp) / so * 100.0 if not (math.isnan(so) or math.isnan(sp)) else math.nan
            if math.isnan(v):
                return "n/a", "not comparable (a run never settles)"
            return fmt(v, 0), "reproduced" if abs(v - paper) <= 15 else "different"

        out.append(
            Claim(
                "attitude", f"§4.3 settling-time improvement vs {name} (%)", f"{paper:.0f}", "(T_other - T_GA-STSMC) / T_other, 2 % settling, slowest axis", imp
            )
        )
    ah = [f"att_whisker_hi_{a}_deg" for a in RPY]
    for pair, paper, name in ((PROP, 0.12, "GA-STSMC"), (SMC, 0.15, "SMC"), (PID, 2.2, "PID")):
        out.append(
            Claim(
                "attitude",
                f"§4.3 box-plot maximum error roll / pitch / yaw, {name} (printed 'm', read as deg)",
                f"{paper}",
                "upper whisker end, 1.5 IQR, whole run, deg",
                _axes(pair, ah, (paper, paper, paper), 3),
            )
        )

    def pitch_range(g: Getter) -> tuple[str, str]:
        a = (_get(g(PROP), "att_whisker_lo_pitch_deg"), _get(g(PROP), "att_whisker_hi_pitch_deg"))
        b = (_get(g(SMC), "att_whisker_lo_pitch_deg"), _get(g(SMC), "att_whisker_hi_pitch_deg"))
        if any(math.isnan(x) for x in (*a, *b)) or b[1] == b[0]:
            return "n/a", "not comparable (no value)"
        n = (1.0 - (a[1] - a[0]) / (b[1] - b[0])) * 100.0
        text = f"GA-STSMC {fmt(a[0])} .. {fmt(a[1])}; SMC {fmt(b[0])} .. {fmt(b[1])}; {fmt(n, 0)} % narrower"
        return text, worst([close(a[0], -1.03), close(a[1], 0.1), close(b[0], -1.7), close(b[1], 1.02)]) + f"; {'narrower' if n > 0 else 'not narrower'}"

    out.append(
        Claim(
            "attitude",
            "§4.3 pitch whisker range, GA-STSMC vs SMC (deg), '24 % narrower' (the printed ends give 58 %)",
            "-1.03 .. 0.1 vs -1.7 .. 1.02",
            "lower .. upper whisker end, whole run; narrower_pct",
            pitch_range,
        )
    )
    # ------------------------------------------------------------------ §4.4
    out.append(
        Claim(
            "helix",
            "§4.4 steady-state position error, proposed (m)",
            "within 0.05",
            "max |e| after 2 s, largest axis",
            lambda g: (fmt(_pos_after(g(PROP)), 3), verdict(_pos_after(g(PROP)), 0.05)),
        )
    )
    for pair, paper, name in ((PROP, 0.1, "proposed"), (PID, 0.4, "PID")):
        out.append(
            Claim(
                "helix",
                f"§4.4 attitude error, {name} (deg)",
                f"within {paper}",
                "max |e| roll/pitch after 2 s",
                lambda g, pair=pair, paper=paper: (fmt(_get(g(pair), "att_max_deg"), 3), verdict(_get(g(pair), "att_max_deg"), paper)),
            )
        )
    out.append(Claim("helix", "§4.4 PID max error x / z (m)", "0.23 / 0.25", "max |e| after 2 s", _axes(PID, ["pos_max_x", "pos_max_z"], (0.23, 0.25), 3)))
    out.append(
        Claim(
            "helix",
            "§4.4 PID max error x / z (m), whole run",
            "0.23 / 0.25",
            "max |e| over the whole run",
            _axes(PID, ["pos_max_all_x", "pos_max_all_z"], (0.23, 0.25), 3),
        )
    )

    def peaks(keys: list[str], tkey: str, papers: tuple[float, ...], t_paper: float, nd: int) -> Callable[[Getter], tuple[str, str]]:
        def f(g: Getter) -> tuple[str, str]:
            m = g(PROP)
            vals = [_get(m, k) for k in keys]
            t = _get(m, tkey)
            v = worst([close(x, p) for x, p in zip(vals, papers)] + [close(t, t_paper)])
            return " / ".join(fmt(x, nd) for x in vals) + f" at {fmt(t)} s", v

        return f

    out.append(
        Claim(
            "helix",
            "§4.4 peak position input x / y / z (m/s^2), time of the x peak",
            "14.6 / 23.8 / 5.2 at 0.23 s",
            "peak |u - g e3| of the law's output (helix not given: ours)",
            peaks([f"pos_input_peak_{a}" for a in XYZ], "pos_input_peak_x_t", (14.6, 23.8, 5.2), 0.23, 1),
        )
    )
    out.append(
        Claim(
            "helix",
            "§4.4 peak attitude input roll / pitch / yaw (rad/s^2), time of the roll peak",
            "0.68 / 0.55 / 0.37 at 0.21 s",
            "peak |tau / I| (helix not given: ours)",
            peaks([f"att_input_peak_{a}" for a in RPY], "att_input_peak_roll_t", (0.68, 0.55, 0.37), 0.21, 2),
        )
    )
    st = [f"pos_settle_{a}_s" for a in XYZ]
    out.append(
        Claim(
            "helix",
            "abstract: stable within (s)",
            "0.15",
            "first time |e| stays within 0.05 m, slowest axis",
            lambda g: (fmt(max(_get(g(PROP), k) for k in st)), verdict(max(_get(g(PROP), k) for k in st), 0.15)),
        )
    )
    out.append(
        Claim(
            "helix",
            "abstract: max errors position (m) / attitude (deg)",
            "0.05 / 0.15",
            "max |e| after 2 s, largest axis / roll-pitch",
            lambda g: (
                f"{fmt(_pos_after(g(PROP)), 3)} / {fmt(_get(g(PROP), 'att_max_deg'), 3)}",
                worst([verdict(_pos_after(g(PROP)), 0.05), verdict(_get(g(PROP), "att_max_deg"), 0.15)]),
            ),
        )
    )
    return out


# ------------------------------------------------------------------------------- columns
#: the claims table's columns: header, and the job of (scenario, pair) in it (None: not flown)
def job_name(column: str, scenario: str, pair: str) -> str:
    """The job whose bag a column reads for a scenario and pair (``docs/results.md``)."""
    if column == "section":
        return f"paper__{scenario}__{pair}" if scenario == "helix" else f"section__{scenario}__{pair}"
    return f"{column}__{scenario}__{pair}"


def _reading(results: Mapping[str, Metrics], status: Mapping[str, str], names: Callable[[str], str]) -> tuple[Getter, list[str]]:
    """A getter over jobs ``names(pair)`` and the list it fills with the statuses of the runs it read that did not end ok."""
    bad: list[str] = []

    def g(pair: str) -> Metrics | None:
        name = names(pair)
        st = status.get(name, "ok")
        if st != "ok" and name in results:
            bad.append(f"{PAIR_NAMES.get(pair, pair)} {st.split(':')[0]}")
        return results.get(name)

    return g, bad


def _cell(text: str, bad: list[str]) -> str:
    return text + (f" ({'; '.join(sorted(set(bad)))}: partial run)" if bad else "")


def claims_table(results: Mapping[str, Metrics], columns: list[tuple[str, str]], status: Mapping[str, str] | None = None) -> tuple[list[str], list[list[str]]]:
    """Header and rows of the claims table; ``columns`` are (column key, header); the verdicts are for the section model and the truthful ``bounded``.

    ``status`` (job name -> status): a cell read from a run that did not end ok says so.
    """
    status = status or {}
    header = ["claim", "paper", "statistic", *(h for _, h in columns), "verdict: section model", "verdict: truthful `bounded`"]
    rows = []
    for c in claims():
        cells, verdicts = [], {}
        for key, _ in columns:
            g, bad = _reading(results, status, lambda pair, key=key, section=c.section: job_name(key, section, pair))
            text, v = c.compute(g)
            cells.append(_cell(text, bad))
            verdicts[key] = v
        rows.append([c.claim, c.paper, c.statistic, *cells, verdicts.get("section", ""), verdicts.get("bounded", "")])
    return header, rows


#: model changes from the truthful plant towards a section model, smallest first: (key, header, job name of a pair)
NEEDS: dict[str, list[tuple[str, str, Callable[[str], str]]]] = {
    "position": [
        ("paper", "truthful, `paper`", lambda p: f"paper__position__{p}"),
        ("tilt80", "tilt limit 80 deg (the attitude node's setpoint check 89 deg), thrust to the rotors' maximum", lambda p: f"need_tilt80__position__{p}"),
        ("rotors", "rotor limits off (5000 rad/s in the plant and the controllers), tilt limit 35 deg", lambda p: f"need_rotors__position__{p}"),
        ("tilt80_rotors", "tilt limit 80 deg and rotor limits off", lambda p: f"need_tilt80_rotors__position__{p}"),
        ("ideal_limits", "ideal attitude (point mass), limits on", lambda p: f"section_limits__position__{p}"),
        ("ideal", "ideal attitude, no limits (the section model)", lambda p: f"section__position__{p}"),
    ],
    "attitude": [
        ("paper", "truthful, `paper`", lambda p: f"paper__attitude__{p}"),
        ("eswitch", "truthful, k1 switch on e (eq. 36 as printed)", lambda p: f"need_eswitch__attitude__{p}" if p == PROP else f"paper__attitude__{p}"),
        ("rotors", "rotor limits off (5000 rad/s in the plant and the controllers)", lambda p: f"need_rotors__attitude__{p}"),
        (
            "rotors_e",
            "rotor limits off and k1 switch on e",
            lambda p: f"need_eswitch__attitude_rotors_unbounded__{p}" if p == PROP else f"need_rotors__attitude__{p}",
        ),
        ("rot", "R ~ I in the plant (rotational only, the section model)", lambda p: f"section__attitude__{p}"),
        ("rot_e", "R ~ I and k1 switch on e", lambda p: f"need_eswitch__attitude_rotational_only__{p}" if p == PROP else f"section__attitude__{p}"),
    ],
}


def needs_table(results: Mapping[str, Metrics], status: Mapping[str, str] | None = None) -> tuple[list[str], list[list[str]]]:
    """For each §4.2-4.3 claim with a figure: the claim on each model change (:data:`NEEDS`, smallest first) and the first that reproduces it."""
    width = max(len(v) for v in NEEDS.values())
    header = ["claim", "paper", *(f"({i})" for i in range(width)), "smallest change that reproduces it"]
    rows = []
    for section in ("position", "attitude"):
        variants = NEEDS[section]
        legend = "; ".join(f"({i}) {h}" for i, (_, h, _) in enumerate(variants))
        rows.append([f"**{section} scenario**, Table 3: {legend}", *([""] * (width + 2))])
        for c in claims():
            if c.section != section or c.paper == "-":
                continue
            cells, first = [], None
            for i, (_key, _header, name) in enumerate(variants):
                g, bad = _reading(results, status or {}, name)
                text, v = c.compute(g)
                head = v.split(";")[0]
                cells.append(_cell(f"{text} ({head.split(' (')[0]})" if v else text, bad))
                if first is None and v and ok(v) and not bad:
                    first = i
            need = "none (truthful plant)" if first == 0 else (f"({first})" if first is not None else "none of those tried")
            rows.append([c.claim, c.paper, *cells, *([""] * (width - len(cells))), need])
    return header, rows
