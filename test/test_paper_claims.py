"""The claims table and the 'what the paper's numbers need' table, on made-up metrics (no flights)."""

import math

from hexrotor_control.tools.reproduce import claim_rules as rules
from hexrotor_control.tools.reproduce import claims as pc
from hexrotor_control.tools.reproduce import jobs as reproduce
from hexrotor_control.tools.reproduce import report as reproduce_report


def _row(header, rows, claim_start):
    (row,) = [r for r in rows if r[0].startswith(claim_start)]
    return dict(zip(header, row))


def test_claims_table_reads_each_column_from_its_own_jobs():
    res = {
        "section__position__ta_smrc_ga_stsmc": {"pos_whisker_hi_x": 0.12, "pos_whisker_hi_y": 0.27, "pos_whisker_hi_z": 0.09},
        "paper__position__ta_smrc_ga_stsmc": {"pos_whisker_hi_x": 1.2, "pos_whisker_hi_y": 2.6, "pos_whisker_hi_z": 0.5},
    }
    cols = [("section", "S"), ("paper", "P"), ("bounded", "B")]
    header, rows = pc.claims_table(res, cols)
    r = _row(header, rows, "§4.2 box-plot maximum error x / y / z (m), TA-SMRC")
    assert r["S"] == "0.12 / 0.27 / 0.09" and r["P"] == "1.20 / 2.60 / 0.50" and r["B"] == "n/a / n/a / n/a"
    assert r["verdict: section model"] == "reproduced" and r["verdict: truthful `bounded`"].startswith("not comparable")
    assert len(rows) == len(pc.claims())


def test_the_tuned_column_appears_only_when_a_tuned_run_exists():
    fake = lambda name: reproduce_report.Outcome(reproduce_report.Job(name, "", "", "", None, ""), "ok", {}, "", True, 0.0)  # noqa: E731
    assert [k for k, _ in reproduce_report.claims_columns({"paper__helix__pid_pid": fake("paper__helix__pid_pid")})] == ["section", "paper", "bounded"]
    assert [k for k, _ in reproduce_report.claims_columns({"tuned__helix__pid_pid": fake("tuned__helix__pid_pid")})][-1] == "tuned"


def test_needs_names_the_smallest_change_that_reproduces():
    settle = {f"att_settle_{a}_s": 1.6 for a in rules.RPY}
    fast = {f"att_settle_{a}_s": 0.9 for a in rules.RPY}
    res = {"paper__attitude__ta_smrc_ga_stsmc": settle, "need_eswitch__attitude__ta_smrc_ga_stsmc": settle, "section__attitude__ta_smrc_ga_stsmc": fast}
    header, rows = pc.needs_table(res)
    r = _row(header, rows, "§4.3 GA-STSMC settles within 1 s")
    assert [k for k, _, _ in pc.NEEDS["attitude"]].index("rot") == 4
    assert r["smallest change that reproduces it"] == "(4)"
    assert r["(0)"].startswith("1.60 (worse")
    r = _row(header, rows, "§4.3 k1 stops growing")
    assert r["smallest change that reproduces it"] == "none of those tried"


def test_two_sided_and_qualified_verdicts():
    assert rules.close(0.33, 0.33) == "reproduced" and rules.close(0.2, 0.33).startswith("different (1.6")
    assert rules.close(-0.33, 0.33) == "different"
    assert rules.verdict(-0.11, -0.1) == "reproduced"  # magnitudes
    assert rules.ok("reproduced; TA-SMRC faster") and not rules.ok("reproduced; TA-SMRC not faster") and not rules.ok("worse (2.0x)")
    assert math.isnan(rules._get(None, "x"))


def test_reproduce_flies_the_section_models_and_the_model_changes():
    names = {j.name: j for j in reproduce.jobs()}
    for p in ("ta_smrc_ga_stsmc", "smc_smc", "pid_pid"):
        assert names[f"section__position__{p}"].scenario == "position_point_mass"
        assert names[f"section__position__{p}"].parameters == {"position_node": {"limits.enabled": False}}
        assert names[f"section_limits__position__{p}"].parameters == {}
        assert names[f"section__attitude__{p}"].scenario == "attitude_rotational_only"
        assert f"need_tilt80__position__{p}" in names
        for j in (f"need_rotors__position__{p}", f"need_tilt80_rotors__position__{p}", f"need_rotors__attitude__{p}"):
            assert names[j].scenario.endswith("_rotors_unbounded") and names[j].parameters["attitude_node"]["rotor_speed_max"] == 5000.0
    for variants in pc.NEEDS.values():
        for _, _, name in variants:
            for p, _, _ in rules.PAIRS:
                assert name(p) in names, name(p)


def test_a_cell_read_from_a_diverged_run_says_so_and_never_counts_as_reproducing():
    whiskers = {"pos_whisker_hi_x": 0.12, "pos_whisker_hi_y": 0.26, "pos_whisker_hi_z": 0.1}
    res = {"need_tilt80__position__ta_smrc_ga_stsmc": whiskers, "section_limits__position__ta_smrc_ga_stsmc": whiskers}
    status = {"need_tilt80__position__ta_smrc_ga_stsmc": "diverged at t=2.924 s: vehicle upside down"}
    header, rows = pc.needs_table(res, status)
    r = _row(header, rows, "§4.2 box-plot maximum error x / y / z (m), TA-SMRC")
    assert r["(1)"].endswith("(TA-SMRC+GA-STSMC diverged at t=2.924 s: partial run)")
    assert r["smallest change that reproduces it"] == "(4)"  # (2), (3): rotor limits off, no run here
