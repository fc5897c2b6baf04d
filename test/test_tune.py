"""hexrotor-tune and the `tuned` preset: search space checks, a seeded tuning that improves and resumes, overlays that load."""

import pytest
import yaml

from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.laws.params import config_dir, load_ros_params, preset_paths
from hexrotor_control.tools.cli import tune as tune_cli
from hexrotor_control.tools.tuning import objective as tune_objective
from hexrotor_control.tools.tuning import space as tune_space
from hexrotor_control.tools.tuning import study as tune
from test.campaign_files import SHORT, write_campaign

optuna = pytest.importorskip("optuna")

TINY = {
    "name": "tiny",
    "bases": [
        {"scenario": "train/figure8", "samples": 2},
        {"scenario": "train/climb_yaw", "samples": 1, "set": {"disturbance.acceleration": [0.3, 0.0, 0.2]}},
    ],
    "seed": 5,
    "pairs": [["ta_smrc", "ga_stsmc"]],
    "set": SHORT,
    "vary": {"vehicle.mass_scale": {"uniform": [0.9, 1.1]}, "initial_state.velocity": {"normal": [0.0, 0.1], "size": 3}},
}

SPACE = """
preset: bounded
campaign: {campaign}
position_node:
  ta_smrc:
    c1: {{range: [0.5, 12.0], log: true}}
    a: {{range: [0.5, 20.0], log: true}}
  smc:
    lam: {{range: [0.5, 12.0], log: true}}
attitude_node:
  ga_stsmc:
    c3: {{range: [2.0, 40.0], log: true, axes: all}}
"""

SHIPPED = sorted(config_dir().glob("tuned/*.yaml"))


@pytest.fixture
def tiny(tmp_path):
    camp = write_campaign(tmp_path / "tiny.yaml", TINY)
    space = tmp_path / "space.yaml"
    space.write_text(SPACE.format(campaign=camp))
    return space


def test_the_shipped_space_lies_within_every_declared_range_and_covers_every_pair():
    from hexrotor_control.laws.loops import ATTITUDE_CONTROLLERS, POSITION_CONTROLLERS
    from hexrotor_control.laws.params import TUNED_BASE

    for pair in tune.PAIRS:
        space = tune_space.load_space(pair)
        assert space.dims and space.preset == TUNED_BASE and space.campaign == "train"
        laws = {d.group for d in space.dims} & (set(POSITION_CONTROLLERS) | set(ATTITUDE_CONTROLLERS))
        assert laws == {pair[0], pair[1]}  # the pair's own laws, no other's (plus the groups of every pair: governor, command_filter)


@pytest.mark.parametrize(
    "entry, message",
    [
        ("c: {range: [2.0, 200000.0]}", r"outside the parameter's declared range \[0, 10000\]"),
        ("nope: {range: [1, 2]}", "no such parameter"),
        ("c: {range: [0.0, 5.0], log: true}", "log range needs lo > 0"),
        ("c: {range: [5.0, 1.0]}", "lo < hi"),
        ("boundary: {range: [0.1, 1.0], axes: xyz}", "axes is for a vector"),
        ("c: {range: [1.0, 5.0], axes: diagonal}", "axes must be one of"),
    ],
)
def test_a_bad_space_is_refused_naming_the_entry(tmp_path, entry, message):
    path = tmp_path / "bad.yaml"
    path.write_text(f"attitude_node:\n  smc:\n    {entry}\n")
    with pytest.raises(tune_space.SpaceError, match=message):
        tune_space.load_space(("smc", "smc"), path)


def test_constraints_make_a_combination_infeasible_instead_of_crashing(tmp_path):
    path = tmp_path / "space.yaml"
    path.write_text(
        "campaign: train\nattitude_node:\n  ga_stsmc:\n    k1_init: {range: [0.1, 30.0]}\nconstraints:\n  attitude_node.ga_stsmc: ['k2_init > k1_init**2/4']\n"
    )
    space = tune_space.load_space(("ta_smrc", "ga_stsmc"), path)
    out = tune_objective.evaluate(space, {"attitude.ga_stsmc.k1_init": 20.0})  # k2_init 5 < 100: refused before flying
    assert out["objective"] == tune_objective.INFEASIBLE and "k2_init > k1_init**2/4" in out["infeasible"]
    assert tune_space.holds("k2_init > k1_init**2/4", {"k1_init": 2.0, "k2_init": 5.0})
    with pytest.raises(tune_space.SpaceError, match="names 'k3'"):
        path.write_text("constraints:\n  attitude_node.ga_stsmc: ['k3 > 1']\nattitude_node: {ga_stsmc: {delta: {range: [0.001, 0.1]}}}\n")
        tune_space.load_space(("ta_smrc", "ga_stsmc"), path)


def test_objective_counts_divergence_and_caps_each_sample():
    import numpy as np

    calm = {
        "pos_max": np.full(10, 0.05),
        "att_max_deg": np.full(10, 2.5),
        "tv_rate": np.full(10, 2000.0),
        "saturated": np.zeros(10),
        "diverged": np.zeros(10, bool),
    }
    j = tune_objective.objective(calm)
    assert j["position"] == pytest.approx(0.5) and j["attitude"] == pytest.approx(0.5) and j["chatter"] == pytest.approx(tune_objective.TV_WEIGHT)
    assert j["failures"] == 0.0
    lost = {k: v.copy() for k, v in calm.items()}
    lost["diverged"][:2] = True
    lost["pos_max"][:2] = np.inf
    lost["att_max_deg"][2] = 5.5  # beyond the success rule's 5 deg: a failure, not a divergence
    bad = tune_objective.objective(lost)
    assert bad["position"] == pytest.approx(tune_objective.CAP) and bad["divergence"] == pytest.approx(0.2 * tune_objective.DIV_WEIGHT)
    assert bad["failures"] == pytest.approx(0.3 * tune_objective.FAIL_WEIGHT)
    assert np.isfinite(bad["objective"])


@pytest.mark.slow
def test_tuner_on_a_small_budget_improves_on_the_preset_and_a_rerun_resumes(tiny, tmp_path):
    space = tune_space.load_space(("ta_smrc", "ga_stsmc"), tiny)
    assert [d.name for d in space.dims] == [
        "position.ta_smrc.c1_xy",
        "position.ta_smrc.c1_z",
        "position.ta_smrc.a_xy",
        "position.ta_smrc.a_z",
        "attitude.ga_stsmc.c3",
    ]  # smc's group is not this pair's
    url = f"sqlite:///{tmp_path / 'study.db'}"
    study = tune.run_study(space, url, "s", seed=3, trials=6, progress=False)
    first = tune.budget_trials(study, 6)
    assert len(first) == 6 and first[0].params == tune_space.start_values(space)  # trial 0: the preset's gains, as near as the space gets
    assert first[0].params["position.ta_smrc.a_xy"] == pytest.approx(4.5)  # a = (6, 3, 2): the mean of x and y
    preset = study.user_attrs["preset_objective"]["objective"]
    best = tune.best_trial(study, 6)
    assert best.number > 0 and best.value < min(preset, first[0].value)  # a sampled trial beats the preset's gains
    # a re-run with a larger budget continues the stored study: the first six trials are kept
    again = tune.run_study(space, url, "s", seed=3, trials=8, progress=False)
    trials = tune.budget_trials(again, 8)
    assert len(trials) == 8 and [t.params for t in trials[:6]] == [t.params for t in first]
    # one worker and a seed: the same trials again in a fresh study
    other = tune.run_study(space, f"sqlite:///{tmp_path / 'other.db'}", "s", seed=3, trials=6, progress=False)
    assert [t.params for t in tune.budget_trials(other, 6)] == [t.params for t in first]
    with pytest.raises(tune_space.SpaceError, match="seed"):
        tune.open_study(space, url, "s", seed=4)
    # the overlay: both nodes' sections, the pair's laws, the tuned values over the preset
    path, info = tune.write_overlay(space, again, 8, 3, "hexrotor-tune --test", tmp_path / "tuned")
    text = path.read_text()
    assert text.startswith("# Tuned gains of the pair ta_smrc + ga_stsmc") and "Budget: 8 trials, TPE sampler seed 3" in text
    cfg = LoopConfig.from_trees(*(load_ros_params([*preset_paths("bounded"), path], n) for n in ("position_node", "attitude_node")))
    assert cfg.position["controller"] == "ta_smrc" and cfg.attitude["controller"] == "ga_stsmc"
    b = info["best"].params
    assert cfg.position_groups["ta_smrc"]["c1"] == pytest.approx((b["position.ta_smrc.c1_xy"],) * 2 + (b["position.ta_smrc.c1_z"],), rel=1e-5)
    assert cfg.attitude_groups["ga_stsmc"]["c3"] == pytest.approx((b["attitude.ga_stsmc.c3"],) * 3, rel=1e-5)
    assert cfg.position_groups["ta_smrc"]["c2"] == (4.0, 5.0, 1.0)  # not tuned: the preset's
    assert tune.plot_history(space, again, 8, tmp_path).stat().st_size > 1000


def test_cli_refuses_a_missing_preset_pair_and_a_bad_pair(tiny, capsys):
    assert tune_cli.main(["--pair", "smc", "--space", str(tiny), "--no-progress"]) == 2
    assert "position,attitude" in capsys.readouterr().err


def test_tuned_preset_takes_the_pair_and_names_a_missing_overlay(tmp_path, monkeypatch):
    import hexrotor_control.laws.params as params

    monkeypatch.setattr(params, "config_dir", lambda: tmp_path)
    for f in config_dir().glob("*.yaml"):
        (tmp_path / f.name).write_text(f.read_text())
    (tmp_path / "tuned").mkdir()
    (tmp_path / "tuned" / "pid_pid.yaml").write_text(
        yaml.safe_dump({"/**/position_node": {"ros__parameters": {"controller": "pid", "pid": {"kp": [1.0, 2.0, 3.0]}}}})
    )
    base = [f"{n}.yaml" for n in params.PRESETS[params.TUNED_BASE]]
    assert [p.name for p in preset_paths("tuned", "pid", "pid")] == [*base, "pid_pid.yaml"]
    assert LoopConfig.from_file("tuned", "pid", "pid").position_groups["pid"]["kp"] == (1.0, 2.0, 3.0)
    with pytest.raises(FileNotFoundError, match=r"no overlay for the pair smc \+ pid.*it has: tuned/pid_pid.*hexrotor-tune --pair smc,pid"):
        LoopConfig.from_file("tuned", "smc", "pid")
    with pytest.raises(FileNotFoundError, match="ta_smrc \\+ ga_stsmc"):  # no laws given: the pair of paper.yaml
        preset_paths("tuned")


@pytest.mark.skipif(not SHIPPED, reason="no overlay shipped yet (hexrotor-tune --all writes them)")
@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_every_shipped_overlay_loads_in_the_runner_and_in_the_nodes(path, ros_context):
    from hexrotor_control.graph.nodes.attitude_node import AttitudeNode
    from hexrotor_control.graph.nodes.position_node import PositionNode
    from hexrotor_control.laws.params import flatten
    from hexrotor_control.tools.bringup.spec import GraphSpec

    doc = yaml.safe_load(path.read_text())
    pair = (doc["/**/position_node"]["ros__parameters"]["controller"], doc["/**/attitude_node"]["ros__parameters"]["controller"])
    assert path.stem == f"{pair[0]}_{pair[1]}"
    assert "# Command: hexrotor-tune" in path.read_text()
    cfg = LoopConfig.from_file("tuned", *pair)
    spec = GraphSpec("helix", *pair, params="tuned")
    for kind, section, tree in ((PositionNode, "position_node", cfg.position_groups), (AttitudeNode, "attitude_node", cfg.attitude_groups)):
        want = flatten(doc[f"/**/{section}"]["ros__parameters"])
        node = kind(context=ros_context, cli_args=spec.ros_args(section))
        try:
            for name, value in want.items():
                got = node.get_parameter(name).value
                assert (list(got) if isinstance(value, list) else got) == pytest.approx(value), name
                group, _, leaf = name.partition(".")
                if leaf:  # and the runner's configuration holds the same value
                    assert (list(tree[group][leaf]) if isinstance(value, list) else tree[group][leaf]) == pytest.approx(value), name
        finally:
            node.destroy_node()


PROPOSED = config_dir() / "tuned" / "ta_smrc_ga_stsmc.yaml"


@pytest.mark.slow
@pytest.mark.skipif(not PROPOSED.exists(), reason="no overlay of the proposed pair shipped yet (hexrotor-tune --all writes it)")
def test_the_graph_flies_with_tuned_as_the_runner_does(ros_context, tmp_path):
    import numpy as np

    from hexrotor_control.runner.run import simulate
    from hexrotor_control.tools.bringup.composed import InProcessGraph
    from hexrotor_control.tools.bringup.monitoring import score
    from hexrotor_control.tools.bringup.spec import GraphSpec
    from hexrotor_sim.scenarios.schema import load, scenario_dir

    doc = yaml.safe_load((scenario_dir() / "helix.yaml").read_text())
    doc["duration"] = 2.5
    path = tmp_path / "short_helix.yaml"
    path.write_text(yaml.safe_dump(doc))
    spec = GraphSpec(str(path), params="tuned")  # no laws given: paper.yaml's pair, with its overlay
    graph = InProcessGraph([spec], ros_context)
    try:
        assert graph.spin_until_done(timeout=300)
        res = score(graph.monitors[0], spec)
    finally:
        graph.close()
    runner = simulate(load(path), LoopConfig.from_file("tuned", "ta_smrc", "ga_stsmc"))
    assert res.ok and runner.ok and len(res.series["t"]) == len(runner.series["t"]) == 625
    # Not 1e-9 as with bounded (test_graph): the graph's body-frame velocity round trip (1e-16) is amplified by settling's
    # switching laws (sgn(s) in the adaptation and the noise estimate of s) to 2e-7 m over 2.5 s here: the same flight.
    np.testing.assert_allclose(res.series["position"], runner.series["position"], atol=1e-6)
    bounded = simulate(load(path), LoopConfig.from_file("bounded", "ta_smrc", "ga_stsmc"))
    assert np.abs(bounded.series["rotor_cmd"] - runner.series["rotor_cmd"]).max() > 1.0  # the overlay's gains are flown, not bounded's
