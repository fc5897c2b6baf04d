"""Monte Carlo campaigns: sampling, the batched runner in a campaign, parallel and Dask runs, worst-sample replay."""

import collections
import os

import numpy as np
import pytest
import yaml

from hexrotor_control.runner import campaign as cp
from hexrotor_control.runner import campaign_spec as cs
from hexrotor_control.tools.analysis import campaign_outputs
from hexrotor_control.tools.run_config import resolve_campaign
from hexrotor_sim.scenarios.schema import ScenarioError, load
from test.campaign_files import SHORT, VEHICLE, write_campaign

SMALL = {
    "name": "small",
    "base": "helix",
    "samples": 6,
    "seed": 3,
    "batch_size": 3,
    "pairs": [["ta_smrc", "ga_stsmc"], ["pid", "pid"]],
    "success": {"pos_max": 0.1, "att_max_deg": 5.0},
    "set": {
        "constants": {"r": 1.0, "w": 0.5, "h": 0.2, "kv": 1.0},
        "disturbance.acceleration": ["kv*0.5*sin(0.5*t)", "kv*0.5*cos(0.3*t + pi/4)", "kv*0.2"],
        "wind.drag_coefficient": 0.2,
    },
    "vary": {
        **VEHICLE,
        "constants.kv": {"uniform": [0.0, 4.0]},
        "wind.velocity": {"normal": [0.0, 0.5], "size": 3},
        "odometry_noise.position": {"uniform": [0.0, 0.002]},
        "faults": {"choice": [[], [{"rotor": 1, "time": 5.0, "efficiency": 0.0}]]},
    },
}


@pytest.fixture
def small(tmp_path):
    return write_campaign(tmp_path / "small.yaml", SMALL)



def _run(path, params=None, **kw):
    """``cp.run`` of a campaign file, its presets resolved as ``hexrotor-campaign`` resolves them."""
    return cp.run(*resolve_campaign(path, params), **kw)


def _chunk(path, indices, **kw):
    """``cp.run_chunk`` of a campaign file with its own preset."""
    return cp.run_chunk(str(path), indices, resolve_campaign(path)[1], **kw)

def test_samples_are_reproducible_valid_scenarios(small, tmp_path):
    camp = cs.load_campaign(small)
    a, b = camp.sample_dict(4), cs.load_campaign(small).sample_dict(4)
    assert a == b and a != camp.sample_dict(5)
    assert 0.8 <= a["vehicle"]["mass_scale"] <= 1.2 and len(a["vehicle"]["inertia_scale"]) == 3
    assert a["odometry_noise"]["seed"] != camp.sample_dict(5)["odometry_noise"]["seed"]
    # a sample is an ordinary scenario file
    f = tmp_path / "s.yaml"
    f.write_text(yaml.safe_dump(a))
    assert load(f).vehicle.mass_scale == a["vehicle"]["mass_scale"]
    kinds = {len(camp.sample_dict(i)["faults"]) for i in range(40)}
    assert kinds == {0, 1}


@pytest.mark.parametrize(
    "key, value, message",
    [
        ("vary", {"vehicle.mass_scale": {"uniform": [1.2, 0.8]}}, "lo <= hi"),
        ("vary", {"vehicle.mass_scale": {"uniform": [0.8, 1.2], "normal": [1, 0.1]}}, "exactly one"),
        ("vary", {"vehicle.mass_scal": {"uniform": [0.8, 1.2]}}, "mass_scal"),
        ("vary", {"vehicle.mass_scale": {"uniform": [50, 60]}}, "mass_scale"),
        ("pairs", [["ta_smrc", "pid2"]], "pairs"),
        ("samples", 0, "samples"),
    ],
)
def test_bad_campaigns_are_refused_naming_the_field(tmp_path, key, value, message):
    path = write_campaign(tmp_path / "bad.yaml", {**SMALL, key: value})
    with pytest.raises(ScenarioError, match=message):
        cs.load_campaign(path)


@pytest.mark.slow
def test_campaign_batched_equals_one_at_a_time_and_workers_and_dask(small, tmp_path):
    camp = cs.load_campaign(small)
    one_by_one = _chunk(small, list(range(6)), batched=False)
    serial = _run(small, workers=1, progress=False)
    assert len(serial) == 12
    key = lambda r: (r["position"], r["sample"])  # noqa: E731
    for a, b in zip(sorted(one_by_one, key=key), sorted(serial, key=key)):
        assert a["status"].split(":")[0] == b["status"].split(":")[0]
        for k in cp.KEPT:
            assert b[k] == pytest.approx(a[k], rel=1e-9, abs=1e-12, nan_ok=True), k
    pooled = _run(small, workers=2, progress=False)
    assert cp.table(camp, pooled) == cp.table(camp, serial)
    pytest.importorskip("distributed")
    on_dask = _run(small, workers=2, backend="dask", progress=False)
    assert on_dask == serial  # the same rows, so the same table
    table = cp.table(camp, on_dask)
    assert "| ta_smrc | ga_stsmc | 6 |" in table and "| pid | pid | 6 |" in table
    assert 0 < sum(r["success"] for r in serial) < len(serial)  # the draws span both outcomes: the table is not vacuous
    written = campaign_outputs.write(camp, serial, tmp_path / "out", k=1)
    names = {p.name for p in written}
    assert {"summary.md", "samples.csv", "error_cdf.png"} <= names
    assert len([p for p in written if p.suffix == ".yaml"]) == 2


def test_a_chunk_flown_in_groups_gives_the_rows_of_one_batch(small, monkeypatch):
    """run_chunk's groups (a worker's memory) change no bit of any row, nor their order."""
    from hexrotor_control.laws.loops import LoopConfig

    camp = cs.load_campaign(small)
    sc, cfg = camp.scenario(0), LoopConfig.from_file(camp.spec.params, "pid", "pid")
    whole = _chunk(small, [0, 1, 2, 3, 4])
    assert cp.group_size(sc, cfg) >= 5  # one group
    per_sample = cp.GROUP_BYTES // cp.group_size(sc, cfg)
    monkeypatch.setattr(cp, "GROUP_BYTES", 2 * per_sample + 1)
    assert cp.group_size(sc, cfg) == 2  # five samples: groups of 2, 2, 1
    assert repr(_chunk(small, [0, 1, 2, 3, 4])) == repr(whole)


@pytest.mark.slow
def test_worst_sample_replays_through_the_graph_and_its_bag_opens_in_both_readers(small, tmp_path, domain_id):
    """Must-show 5: a worst sample written by the campaign is an ordinary scenario for the bringup."""
    import rclpy
    from mcap_ros2.reader import read_ros2_messages
    from rclpy.context import Context
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    from hexrotor_control.graph.bag_read import read_metadata
    from hexrotor_control.laws.loops import LoopConfig
    from hexrotor_control.runner.run import simulate
    from hexrotor_control.tools.bringup.composed import InProcessGraph
    from hexrotor_control.tools.bringup.monitoring import score
    from hexrotor_control.tools.bringup.spec import GraphSpec

    camp = cs.load_campaign(small)
    rows = _chunk(small, list(range(6)))
    mine = [r for r in rows if r["position"] == "ta_smrc"]
    worst = cp.worst(camp, mine, 1)[("ta_smrc", "ga_stsmc")][0]
    path = next(p for p in campaign_outputs.write(camp, mine, tmp_path / "out", k=1) if p.suffix == ".yaml")
    assert path.name == f"small_{worst:05d}.yaml"
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    spec = GraphSpec(str(path), "ta_smrc", "ga_stsmc", record=str(tmp_path / "bags"), bag_name="worst")
    graph = InProcessGraph([spec], ctx)
    try:
        graph.spin_until_done(timeout=300)
        result = score(graph.monitors[0], spec)
    finally:
        graph.close()
        rclpy.shutdown(context=ctx)
    runner = simulate(load(path), LoopConfig.from_file("bounded", "ta_smrc", "ga_stsmc"))
    n = min(len(runner.series["t"]), len(result.series["t"]))
    assert n > 100 and (n == len(runner.series["t"]) or not runner.ok)
    assert result.ok == runner.ok
    # Not the runner's numbers to 1e-9 here (they are for the nominal helix, test_graph): the odometry carries the velocity
    # in the body frame, and the round trip's 1e-16 can flip GA-STSMC's sgn(s) where s starts at 0 (docs/campaigns.md).
    np.testing.assert_allclose(result.series["rotor_cmd"][0], runner.series["rotor_cmd"][0], rtol=1e-6)
    bag = tmp_path / "bags" / "worst"
    meta = read_metadata(bag)
    with AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        seen = collections.Counter(conn.topic for conn, _t, raw in reader.messages() if reader.deserialize(raw, conn.msgtype) is not None)
    assert dict(seen) == meta.counts
    decoded = collections.Counter(m.channel.topic for m in read_ros2_messages(str(next(bag.glob("*.mcap")))))
    assert dict(decoded) == meta.counts and decoded["/odometry"] >= n


MULTI = {
    "name": "multi",
    "bases": [{"scenario": "helix", "samples": 3, "set": {"constants.r": 0.8}}, {"scenario": "train/figure8", "samples": 2}],
    "seed": 9,
    "batch_size": 2,
    "pairs": [["ta_smrc", "ga_stsmc"], ["pid", "pid"]],
    "set": SHORT,
    "vary": {**VEHICLE, "odometry_noise.angular_velocity": {"uniform": [0.0, 0.01]}, "initial_state.velocity": {"normal": [0.0, 0.2], "size": 3}},
}


@pytest.mark.slow
def test_multi_base_campaign_batches_by_base_and_equals_one_at_a_time(tmp_path):
    path = write_campaign(tmp_path / "multi.yaml", MULTI)
    camp = cs.load_campaign(path)
    assert camp.spec.samples == 5 and [camp.base_of(i) for i in range(5)] == ["helix"] * 3 + ["train/figure8"] * 2
    assert cp.tasks(camp) == [[0, 1], [2], [3, 4]]  # a batch never mixes two references
    assert camp.sample_dict(1)["constants"]["r"] == 0.8 and "r" not in camp.sample_dict(3).get("constants", {})  # the base's own set
    assert "base train/figure8" in camp.sample_dict(4)["description"]
    one_by_one = _chunk(path, list(range(5)), batched=False)
    batched = _run(path, progress=False)
    key = lambda r: (r["position"], r["sample"])  # noqa: E731
    for a, b in zip(sorted(one_by_one, key=key), sorted(batched, key=key)):
        assert a["base"] == b["base"] == camp.base_of(a["sample"])
        assert a["status"] == b["status"]
        for k in cp.KEPT:
            assert b[k] == pytest.approx(a[k], rel=1e-9, abs=1e-12, nan_ok=True), k
    table = cp.table(camp, batched)
    assert "| helix | ta_smrc | ga_stsmc | 3 |" in table and "| train/figure8 | pid | pid | 2 |" in table
    written = campaign_outputs.write(camp, batched, tmp_path / "out", k=1)
    assert (tmp_path / "out" / "samples.csv").read_text().splitlines()[0].startswith("sample,base,position,attitude,status")
    assert len([p for p in written if p.suffix == ".yaml"]) == 2
    # several presets side by side: a row per (preset, pair), the worst samples per preset
    both = _run(path, progress=False, params=["paper", "bounded"])
    assert len(both) == 20 and [r["params"] for r in both[::5]] == ["paper", "paper", "bounded", "bounded"]
    rows = cp.summary(camp, both)
    assert [(r["params"], r["position"]) for r in rows] == [("paper", "ta_smrc"), ("paper", "pid"), ("bounded", "ta_smrc"), ("bounded", "pid")]
    assert [r for r in both if r["params"] == "bounded"] == [{k: v for k, v in r.items()} | {"params": "bounded"} for r in batched]
    assert "| params | position | attitude |" in cp.table(camp, both)
    assert {p.parent.parent.name for p in campaign_outputs.write(camp, both, tmp_path / "both", k=1) if p.suffix == ".yaml"} == {"paper", "bounded"}
    with pytest.raises(FileNotFoundError, match="no parameter file"):
        _run(path, progress=False, params=["nonexistent.yaml"])


@pytest.mark.parametrize(
    "change, message",
    [
        ({"base": "helix"}, "exactly one of base"),
        ({"samples": 4}, r"sum of the bases' samples \(5\)"),
        ({"bases": [{"scenario": "nope", "samples": 1}]}, "cannot read the base scenario"),
    ],
)
def test_bad_multi_base_campaigns_are_refused(tmp_path, change, message):
    path = write_campaign(tmp_path / "bad.yaml", {**MULTI, **change})
    with pytest.raises(ScenarioError, match=message):
        cs.load_campaign(path)


def test_shipped_train_and_validate_campaigns_cover_different_references():
    train, val = cs.load_campaign("train"), cs.load_campaign("validate")
    assert train.spec.seed != val.spec.seed and {b[0] for b in train.bases}.isdisjoint({b[0] for b in val.bases})
    refs = lambda c: {str(c.scenario(first).reference) for _, first, _, _, _ in c.bases}  # noqa: E731
    assert refs(train).isdisjoint(refs(val))
    assert 20 <= train.spec.samples <= 60 and all(train.scenario(f).duration <= 10 for _, f, _, _, _ in train.bases)
    assert val.spec.samples >= 200

@pytest.mark.ray
def test_campaign_on_a_local_ray_cluster_equals_the_local_pool(small, tmp_path):
    """``--backend ray`` on a local cluster (``ray.init``: random ports) gives the local pool's rows, and its samples.csv byte for byte."""
    pytest.importorskip("ray")
    camp = cs.load_campaign(small)
    pooled = _run(small, workers=2, progress=False)
    on_ray = _run(small, workers=2, backend="ray", progress=False)
    assert on_ray == pooled
    campaign_outputs.write(camp, pooled, tmp_path / "local", k=1)
    campaign_outputs.write(camp, on_ray, tmp_path / "ray", k=1)
    assert (tmp_path / "ray" / "samples.csv").read_bytes() == (tmp_path / "local" / "samples.csv").read_bytes()
    assert (tmp_path / "ray" / "summary.md").read_text() == (tmp_path / "local" / "summary.md").read_text()
