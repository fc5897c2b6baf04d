"""The stress campaign lies outside the training one; several campaigns side by side, with the ranking check."""

from hexrotor_control.runner import campaign_spec as cs
from hexrotor_control.tools.analysis.campaign_outputs import side_by_side


def _range(camp, path):
    d = camp.spec.vary[path]
    return d.uniform


def test_stress_draws_beyond_the_training_campaign():
    train, stress = cs.load_campaign("train"), cs.load_campaign("stress")
    assert {b[0] for b in train.bases}.isdisjoint({b[0] for b in stress.bases})
    for path in ("vehicle.mass_scale", "constants.sx", "constants.kv", "constants.kw"):
        lo, hi = _range(train, path)
        slo, shi = _range(stress, path)
        assert shi > hi and (slo < lo or path in ("constants.kv", "constants.kw")), path
    sc = stress.scenario(3)
    assert sc.wind.dryden is not None and sc.wind.drag_coefficient > 0
    seeds = {stress.scenario(i).wind.dryden.seed for i in range(5)}
    assert len(seeds) == 5  # each sample its own turbulence
    assert {stress.scenario(i).faults[0].rotor for i in range(40)} > {1}


def _rows(camp, rates):
    rows = []
    for pair, k in rates.items():
        for i in range(20):
            rows.append({"sample": i, "base": camp.base_of(i), "params": "tuned", "position": pair[0], "attitude": pair[1], "status": "ok"})
            rows[-1].update({"success": i < k, "pos_max": 0.01 * (i + 1), "att_max_deg": 1.0})
    return rows


def test_side_by_side_flags_a_ranking_that_turns_over(tmp_path):
    camp = cs.load_campaign("stress")
    camp.spec = camp.spec.model_copy(update={"samples": 20, "bases": [camp.spec.bases[0].model_copy(update={"samples": 20})]})
    camp.bases = [(camp.bases[0][0], 0, 20, camp.bases[0][3], {})]
    other = cs.load_campaign("stress")
    other.spec = camp.spec.model_copy(update={"name": "other"})
    other.bases = camp.bases
    pid, smc, prop = ("pid", "pid"), ("smc", "smc"), ("ta_smrc", "ga_stsmc")
    first = _rows(camp, {prop: 20, smc: 16, pid: 10})  # proposed 20 points ahead of smc
    second = _rows(other, {prop: 12, smc: 16, pid: 10})  # ... and 20 behind it on the other
    path = side_by_side([(camp, first), (other, second)], tmp_path, "cmd")
    text = path.read_text()
    assert path.name == "stress_other.md"
    assert "| tuned | ta_smrc | ga_stsmc | 100.0% (83.9-100.0) | 60.0% (38.7-78.1) |" in text
    assert "| tuned | ta_smrc+ga_stsmc | smc+smc | +20.0 | -20.0 | no |" in text
    assert "| tuned | ta_smrc+ga_stsmc | pid+pid | +50.0 | +10.0 | yes |" in text
