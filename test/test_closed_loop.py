import numpy as np
import pytest

from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.runner import run as runner
from hexrotor_control.tools.cli import run as cli
from hexrotor_sim.scenarios.schema import from_dict, load

PAIRS = [("ta_smrc", "ga_stsmc"), ("smc", "smc"), ("pid", "pid")]


@pytest.fixture(scope="module")
def nine():
    return {(s, pc): runner.simulate(load(s), LoopConfig.from_file("bounded", pc, ac)) for s in ("position", "attitude", "helix") for pc, ac in PAIRS}


def test_nine_runs_finite_and_complete(nine):
    for key, r in nine.items():
        assert r.ok, (key, r.status)
        fields = [
            "position",
            "velocity",
            "quaternion",
            "euler",
            "angular_velocity",
            "setpoint",
            "thrust",
            "setpoint_filtered",
            "att_error",
            "torque",
            "rotor_cmd",
            "force",
        ]
        if key[0] != "attitude":
            fields += ["ref_position", "pos_error"] + (["pos_surface", "disturbance_estimate"] if key[1] == "ta_smrc" else [])
        if key[1] in ("ta_smrc", "smc"):
            fields += ["att_surface"] + (["k1", "k2"] if key[1] == "ta_smrc" else [])
        for name in fields:
            assert np.all(np.isfinite(r.series[name])), (key, name)
        assert len(r.series["t"]) == 2500


def test_proposed_pair_tracks_helix(nine):
    m = nine[("helix", "ta_smrc")].metrics
    assert max(m["pos_max_x"], m["pos_max_y"], m["pos_max_z"]) < 0.05  # after the 2 s transient
    assert m["att_max_deg"] < 0.2 and m["att_max_yaw_deg"] < 0.2


def test_table3_as_printed_is_reported_not_hidden():
    r = runner.simulate(load("helix"), LoopConfig.from_file("paper"))
    assert r.ok and all(np.isfinite(v) for v in r.metrics.values() if v == v)
    # the documented finding: Table 3 as printed limit-cycles between the tilt limits (far outside the 0.05 m bound)
    assert r.metrics["pos_max_x"] > 0.2 and r.metrics["rotor_saturated_frac"] > 0.1


def test_divergence_is_a_status_not_a_traceback():
    sc = from_dict(
        {"name": "storm", "duration": 5.0, "reference": {"kind": "position", "position": [0, 0, 0]}, "disturbance": {"acceleration": ["200*sin(t)", 0, 0]}}
    )
    r = runner.simulate(sc, LoopConfig.from_file("bounded"))
    assert not r.ok and r.status.startswith("diverged at t=")
    assert np.all(np.isfinite(r.series["position"]))


def test_plant_step_convergence():
    cfg = LoopConfig.from_file("bounded")
    a = runner.simulate(load("helix"), cfg, dt=1e-3)
    b = runner.simulate(load("helix"), cfg, dt=2.5e-4)
    assert np.abs(a.series["position"] - b.series["position"]).max() < 1e-4


def test_cli_prints_table_and_writes_series(tmp_path, capsys):
    out = tmp_path / "h.npz"
    assert cli.main(["--scenario", "helix", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "| helix | ta_smrc | ga_stsmc | ok |" in text
    data = np.load(out)
    assert data["position"].shape == (2500, 3)
    assert cli.main(["--scenario", "nope"]) == 2
