"""Robustness cases beyond the paper, and the reproduce command's plumbing."""

import json

import numpy as np
import pytest

from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.runner.run import simulate
from hexrotor_sim.scenarios.schema import available, load

ROBUST = [n for n in available() if n.startswith("robustness/")]


def test_every_robustness_case_is_a_valid_scenario_file():
    names = {n.split("/")[1] for n in ROBUST}
    assert {"helix_mass_plus20", "helix_mass_minus20", "helix_inertia_plus30", "helix_inertia_minus30", "helix_motor_lag",
            "helix_noise", "helix_wind_gusts", "helix_rotor1_fail_realloc", "helix_rotor1_fail_no_realloc"} <= names  # fmt: skip
    for n in ROBUST:
        sc = load(n)
        assert sc.compile().position is not None


def test_rotor1_failure_reallocation_keeps_the_helix():
    cfg = LoopConfig.from_file("bounded", "ta_smrc", "ga_stsmc")
    with_realloc = simulate(load("helix_rotor1_fail_realloc"), cfg)
    without = simulate(load("helix_rotor1_fail_no_realloc"), cfg)
    assert with_realloc.ok
    assert with_realloc.metrics["pos_max_norm"] < 0.2  # after 7 s (the scenario's transient), failure at 5 s
    # the same run without re-allocation does worse: it flips or leaves the 0.2 m bound
    assert (not without.ok) or without.metrics["pos_max_norm"] > with_realloc.metrics["pos_max_norm"]
    t = with_realloc.series["t"]
    rotor1 = with_realloc.series["rotor_cmd"][t > 5.01, 0]
    assert np.all(rotor1 == 0.0)  # the re-allocated mixer stops asking the dead rotor for thrust


def test_noise_is_deterministic_per_seed():
    cfg = LoopConfig.from_file("bounded", "pid", "pid")
    a = simulate(load("helix_noise"), cfg, duration=2.0)
    b = simulate(load("helix_noise"), cfg, duration=2.0)
    np.testing.assert_array_equal(a.series["position"], b.series["position"])


@pytest.mark.slow
def test_reproduce_job_through_the_graph(tmp_path):
    pytest.importorskip("rclpy")
    from hexrotor_control.tools.cli.reproduce import main as reproduce_main
    from hexrotor_control.tools.reproduce import jobs as reproduce

    names = [j.name for j in reproduce.jobs()]
    assert len(names) == len(set(names))
    for preset in ("paper", "bounded"):
        for sc in ("position", "attitude", "helix"):
            for pc, ac in reproduce.PAIRS:
                assert f"{preset}__{sc}__{pc}_{ac}" in names
    assert reproduce_main(["--out", str(tmp_path / "r"), "--only", "bounded__helix__ta_smrc_ga_stsmc", "--workers", "1", "--domain-base", "170"]) == 0
    (run,) = json.loads((tmp_path / "r" / "runs.json").read_text())
    assert run["status"] == "ok" and run["metrics"]["pos_max_x"] < 0.05
    assert (tmp_path / "r" / "bags" / run["bag"] / "metadata.yaml").exists()


def test_verdict_rule():
    from hexrotor_control.tools.reproduce.claim_rules import verdict

    assert verdict(0.05, 0.1) == "better"
    assert verdict(0.11, 0.1) == "reproduced"
    assert verdict(0.3, 0.1) == "worse (3.0x)"
