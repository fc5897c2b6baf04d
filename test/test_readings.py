"""The readings the paper leaves open: eq. 20's sign law, eq. 2's d_v / m, the 6 deg step, and the statistics they are scored with."""

import numpy as np
import pytest
import yaml

from hexrotor_control.laws.ta_smrc import TaSmrc
from hexrotor_control.laws.types import PositionReference
from hexrotor_control.tools.reproduce import claim_rules as rules
from hexrotor_control.tools.reproduce import jobs as reproduce
from hexrotor_control.tools.reproduce import readings
from hexrotor_sim import paper_statistics as ps
from hexrotor_sim.plant.airframe import Airframe
from hexrotor_sim.plant.dynamics import Plant
from hexrotor_sim.plant.section_models import PointMassPlant
from hexrotor_sim.plant.vehicle import SimulatedVehicle
from hexrotor_sim.scenarios.schema import load, scenario_dir

ZERO = np.zeros(3)


def _step(law: TaSmrc, e: list[float], de: list[float], dt: float = 0.02) -> None:
    law.update(dt, np.array(e), np.array(de), PositionReference(ZERO, ZERO, ZERO, 0.0, 0.0))


def test_sign_adaptation_moves_d_hat_by_k_dt_against_the_sign_of_s():
    law = TaSmrc({"adaptation": "sign", "k": 2.0})
    _step(law, [0.1, -0.2, 0.0], [0.0, 0.0, 0.0])
    s = law.sliding_surface
    assert s[0] > 0 and s[1] < 0 and s[2] == 0.0
    np.testing.assert_array_equal(law.disturbance_estimate, [0.04, -0.04, 0.0])  # k dt sgn(S), whatever |S|
    _step(law, [10.0, -0.001, 0.0], [0.0, 0.0, 0.0])
    np.testing.assert_allclose(law.disturbance_estimate, [0.08, -0.08, 0.0], rtol=0, atol=1e-15)


def test_gradient_adaptation_is_k_s_and_the_default():
    law = TaSmrc({"k": 2.0})
    assert law.adaptation == "gradient"
    _step(law, [0.1, -0.2, 0.0], [0.3, 0.0, 0.0])
    np.testing.assert_allclose(law.disturbance_estimate, 2.0 * 0.02 * law.sliding_surface, rtol=1e-15)


def test_sign_adaptation_keeps_the_leakage_and_the_bound():
    law = TaSmrc({"adaptation": "sign", "k": 100.0, "leakage": 1.0, "d_hat_max": 1.5})
    for _ in range(3):
        _step(law, [1.0, -1.0, 0.0], ZERO.tolist())
    np.testing.assert_array_equal(law.disturbance_estimate, [1.5, -1.5, 0.0])
    law = TaSmrc({"adaptation": "sign", "k": 0.0, "leakage": 10.0})
    law.disturbance_estimate[:] = [1.0, 1.0, 1.0]
    _step(law, [1.0, -1.0, 0.0], ZERO.tolist(), dt=0.01)
    np.testing.assert_allclose(law.disturbance_estimate, [0.9, 0.9, 0.9])


def test_sign_adaptation_batch_equals_single_laws():
    rng = np.random.default_rng(3)
    batch, singles = TaSmrc({"adaptation": "sign"}, batch=4), [TaSmrc({"adaptation": "sign"}) for _ in range(4)]
    for _ in range(20):
        p, v = rng.normal(size=(4, 3)), rng.normal(size=(4, 3))
        batch.update(0.02, p, v, PositionReference(np.zeros((4, 3)), np.zeros((4, 3)), np.zeros((4, 3)), 0.0, 0.0))
        for b, law in enumerate(singles):
            law.update(0.02, p[b], v[b], PositionReference(ZERO, ZERO, ZERO, 0.0, 0.0))
    np.testing.assert_array_equal(batch.disturbance_estimate, np.array([law.disturbance_estimate for law in singles]))


def test_an_unknown_adaptation_law_is_refused():
    with pytest.raises(ValueError, match="ta_smrc.adaptation"):
        TaSmrc({"adaptation": "sgn"})


def _push(plant_cls, per_mass: bool) -> float:
    """x velocity after 0.1 s at hover under a constant d_v = 2 along x."""
    af = Airframe()
    plant = plant_cls(af, disturbance=lambda t: ((2.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)), disturbance_per_mass=per_mass)
    plant.advance(100)
    return float(plant.velocity[0])


@pytest.mark.parametrize("plant_cls", [Plant, PointMassPlant])
def test_d_v_is_an_acceleration_by_default_and_a_force_divided_by_m_as_eq_2_prints(plant_cls):
    m = Airframe().mass
    assert _push(plant_cls, False) == pytest.approx(0.2, rel=1e-9)
    assert _push(plant_cls, True) == pytest.approx(0.2 / m, rel=1e-9)


def test_the_scenario_field_reaches_the_plant():
    assert load("position").disturbance.divide_by_mass is False
    sc = load("position_dv_force")
    assert sc.disturbance.divide_by_mass is True
    vehicle = SimulatedVehicle(sc, 250.0)
    assert vehicle.plant._phys[0, 7] == pytest.approx(1.0 / vehicle.plant.airframe.mass)
    assert SimulatedVehicle(load("position"), 250.0).plant._phys[0, 7] == 1.0


#: the readings' scenario variants: base, and what differs from it (besides name and description)
VARIANTS = {
    "attitude_6deg": ("attitude", ("reference", "attitude"), ["pi/30", "pi/30", "pi/30"]),
    "attitude_rotational_only_6deg": ("attitude_rotational_only", ("reference", "attitude"), ["pi/30", "pi/30", "pi/30"]),
    "position_dv_force": ("position", ("disturbance", "divide_by_mass"), True),
    "position_point_mass_dv_force": ("position_point_mass", ("disturbance", "divide_by_mass"), True),
}


@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_reading_scenarios_differ_from_their_base_in_one_field(name):
    base, (group, key), value = VARIANTS[name]
    d, b = (yaml.safe_load((scenario_dir() / f"{n}.yaml").read_text()) for n in (name, base))
    assert d[group].pop(key) == value and b[group].pop(key, None) != value
    for k in ("name", "description"):
        d.pop(k), b.pop(k)
    assert d == b
    assert np.degrees(load("attitude_6deg").compile().attitude.sample(np.zeros(1))[0]) == pytest.approx([6.0] * 3)


def test_whiskers_over_a_window_take_only_its_samples():
    t = np.arange(0.0, 10.0, 0.004)
    e = np.where(t < 1.0, -np.radians(30.0) * np.exp(-5.0 * t), 0.0)
    s = ps.paper_statistics({"t": t, "att_error": np.stack([e, e, e], axis=1)}, attitude_only=True)
    for w in ps.WHISKER_WINDOWS:
        sel = np.degrees(e[(t >= w[0]) & (t <= w[1] + 1e-9)])
        assert (s[f"att_whisker_lo_pitch_deg{ps.window_suffix(w)}"], s[f"att_whisker_hi_pitch_deg{ps.window_suffix(w)}"]) == ps.box_whiskers(sel)
    assert s["att_whisker_lo_pitch_deg_w0_1"] < -20.0 and s["att_whisker_lo_pitch_deg"] > -1e-3  # the span decides
    assert ps.window_suffix((2.0, 10.0)) == "_w2_10"


def test_the_maximum_after_the_transient_is_read_beside_the_whisker_end():
    # the whisker end far off, max |e| after 2 s as printed: only the max-after statistic reproduces
    m = {"pos_whisker_hi_x": 1.0, "pos_whisker_hi_y": 1.0, "pos_whisker_hi_z": 1.0, "pos_max_x": 0.12, "pos_max_y": 0.25, "pos_max_z": 0.11}
    res = {"paper__position__ta_smrc_ga_stsmc": m}
    header, rows = readings.readings_table(res)
    i = next(k for k, r in enumerate(rows) if r[0].startswith("§4.2 box-plot maximum error x / y / z (m), TA-SMRC"))
    mine = [r for r in rows[i:] if r[2] == "max |e| after the 2 s transient" and r[3] == "truthful"][0]
    assert mine[header.index("(0)")] == "0.12 / 0.25 / 0.11 (reproduced)"
    assert rows[i][header.index("(0)")].endswith("(worse)")  # the whole-run whisker end
    sets = dict(readings.smallest_sets(res))
    assert sets["§4.2 box-plot maximum error x / y / z (m), TA-SMRC"] == "{maximum as max |e| after 2 s}"
    assert sets["§4.3 GA-STSMC settles within 1 s"].startswith("none: ")


def test_the_smallest_set_counts_run_model_and_statistic_readings():
    settle = {f"att_settle_{a}_s": 1.6 for a in rules.RPY}
    fast = {f"att_settle_{a}_s": 0.9 for a in rules.RPY}
    res = {
        "paper__attitude__ta_smrc_ga_stsmc": settle,
        "section__attitude__ta_smrc_ga_stsmc": settle,
        "reading__attitude_6deg__none__ta_smrc_ga_stsmc": settle,
        "reading__attitude_rotational_only_6deg__none__ta_smrc_ga_stsmc": fast,
    }
    assert dict(readings.smallest_sets(res))["§4.3 GA-STSMC settles within 1 s"] == "{the §4.1 step as 6 deg per axis, section model}"
    res["reading__attitude_6deg__none__ta_smrc_ga_stsmc"] = fast
    assert dict(readings.smallest_sets(res))["§4.3 GA-STSMC settles within 1 s"] == "{the §4.1 step as 6 deg per axis}"


def test_reproduce_flies_every_combination_of_the_run_readings():
    names = {j.name: j for j in reproduce.jobs()}
    for section in readings.RUN_READINGS:
        for rs in readings.subsets(section):
            for model in (False, True):
                for pair, _, _ in rules.PAIRS:
                    assert readings.job_name(section, rs, model, pair) in names
    sign = names["reading__position_point_mass_dv_force__sign__ta_smrc_ga_stsmc"]
    assert sign.scenario == "position_point_mass_dv_force" and sign.preset == "paper"
    assert sign.parameters == {"position_node": {"limits.enabled": False, "ta_smrc.adaptation": "sign"}}
    # the sign law is TA-SMRC's: the other pairs read their runs without it
    assert readings.job_name("position", readings.RUN_READINGS["position"], False, "smc_smc") == "reading__position_dv_force__none__smc_smc"
    assert names["reading__attitude_6deg__none__pid_pid"].position_controller is None


def test_span_whiskers_are_the_whiskers_of_each_prefix():
    t = np.arange(0.0, 3.0, 0.004)
    e = -6.0 * np.exp(-2.0 * t)
    scan = readings.span_whiskers(t, e, step=0.5)
    assert [x[0] for x in scan] == [0.5, 1.0, 1.5, 2.0, 2.5]
    for T, lo, hi in scan:
        assert (lo, hi) == ps.box_whiskers(e[t <= T + 1e-9])


def test_the_pitch_recheck_names_the_spans_that_give_the_printed_lower_end():
    t = np.arange(0.0, 10.0, 0.004)
    decay = lambda e0, c: e0 * np.exp(-c * t)  # noqa: E731
    runs = {
        "reading__attitude_6deg__none__ta_smrc_ga_stsmc": (t, decay(-6.0, 5.0)),
        "reading__attitude_6deg__none__smc_smc": (t, decay(-6.0, 3.0)),
        "paper__attitude__ta_smrc_ga_stsmc": (t, np.zeros_like(t)),  # never off: no span gives -1.03
    }
    text = readings.pitch_range_recheck(runs.get)
    six = next(line for line in text.splitlines() if line.startswith("* 6 deg step, truthful plant"))
    assert "over 0-T s with T in" in six and "SMC" in six
    T = float(six.split("at T = ")[1].split(" s")[0])
    lo, _ = ps.box_whiskers(decay(-6.0, 5.0)[t <= T + 1e-9])
    assert rules.close(lo, -1.03) == "reproduced"
    assert "* 30 deg step, truthful plant: no span 0-T gives it" in text
    assert "section model" not in text  # not flown here


def test_the_attitude_law_readings_change_the_pairs_they_belong_to():
    names = {j.name: j for j in reproduce.jobs()}
    r_identity = names["reading__attitude__r_identity__smc_smc"].parameters["attitude_node"]
    assert r_identity == {"ga_stsmc.kinematics": "body_rates", "smc.kinematics": "body_rates", "pid.kinematics": "body_rates"}
    both = names["reading__attitude_rotational_only_6deg__r_identity+scalar_gains__ta_smrc_ga_stsmc"]
    assert both.scenario == "attitude_rotational_only_6deg" and both.parameters["attitude_node"]["ga_stsmc.adaptive_gains"] == "scalar"
    # scalar gains are GA-STSMC's: the baselines read their runs without them
    assert readings.job_name("attitude", readings.RUN_READINGS["attitude"], False, "pid_pid") == "reading__attitude_6deg__r_identity__pid_pid"
