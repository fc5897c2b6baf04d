"""Bags that describe themselves: what made a bag is in it, a bag alone is analysed and flown again."""

import shutil
from pathlib import Path

import pytest
import yaml

from hexrotor_control.graph.bag import BagWriter
from hexrotor_control.graph.bag_read import bag_records, readable_records, recover
from hexrotor_control.graph.provenance import provenance, read_origin, reflight
from hexrotor_control.tools.bench.measuring import scenario_file
from hexrotor_control.tools.cli import analyze
from hexrotor_control.tools.cli import run as runner
from hexrotor_control.tools.cli.bag import main as bag_main


def _table(text):
    """The first markdown table of a command's output (the runner's: the bringup prints it at the end)."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("| scenario |"))
    end = next((i for i in range(start, len(lines)) if not lines[i].startswith("|")), len(lines))
    return lines[start:end]


def test_provenance_names_versions_commit_command_and_machine(tmp_path):
    p = provenance(["hexrotor-bringup", "--scenario", "my case.yaml"])
    assert p["command_line"] == "hexrotor-bringup --scenario 'my case.yaml'"
    assert p["numpy_version"] != "unknown" and p["numba_version"] != "unknown"
    assert len(p["git_commit"].split("+")[0]) == 40  # this test runs in a git checkout
    assert p["host"] and p["cpus"] and p["python"]
    from hexrotor_control.graph.provenance import git_commit

    assert git_commit(tmp_path) == "unknown"  # not a checkout


def test_metadata_written_at_start_survives_a_kill_and_recover_keeps_it(tmp_path):
    w = BagWriter(tmp_path, "cut", chunk_size=1024, min_free_bytes=0)
    w.custom_data.update(scenario="my_case", position_controller="pid")
    w.add_attachment("scenario/my_case.yaml", b"name: my_case\n", "application/yaml")
    w.add_metadata("provenance", {"git_commit": "abc"})
    w.write_summary()
    topic = w.add_topic("/chatter", "std_msgs/msg/Header", [], definition="builtin_interfaces/Time stamp\nstring frame_id\n")
    for i in range(200):
        w.write(topic, b"\x00\x01\x00\x00" + bytes(16), i)
    w._file.close()  # killed: no summary, no metadata.yaml
    assert not (w.path / "metadata.yaml").exists()
    scanned = readable_records(w.mcap_path, messages=False)
    assert [m.name for m in scanned.metadata] == ["provenance", "hexrotor"] and scanned.attachments[0].name == "scenario/my_case.yaml"
    assert read_origin(w.path).summary["scenario"] == "my_case"  # read without a summary section
    fixed = recover(w.path)
    metas, atts = bag_records(fixed)
    assert ("provenance", {"git_commit": "abc"}) in metas
    assert atts == [("scenario/my_case.yaml", "application/yaml", b"name: my_case\n")]
    info = yaml.safe_load((fixed / "metadata.yaml").read_text())["rosbag2_bagfile_information"]["custom_data"]
    assert info["scenario"] == "my_case" and info["position_controller"] == "pid"


@pytest.mark.slow
def test_user_scenario_file_flown_recorded_then_analysed_alone_elsewhere(tmp_path, run_bringup, capsys):
    """A user's scenario file through the multi-process bringup with --record; the bag, moved and its file deleted, gives the same table."""
    pytest.importorskip("rclpy")
    from mcap.reader import make_reader

    mine = tmp_path / "mine"
    mine.mkdir()
    path = Path(scenario_file(mine, 3.0))
    p = run_bringup(["--scenario", str(path), "--record", str(tmp_path / "bags"), "--multi-process"], timeout=400)
    assert p.returncode == 0, p.stderr
    printed = _table(p.stdout)
    assert printed[2].startswith("| helix_3s | ta_smrc | ga_stsmc | ok |") and "- |" not in printed[2]
    bag = Path(next(line for line in p.stdout.splitlines() if line.startswith("bag: ")).split(" ", 1)[1])
    assert (tmp_path / "bags" / "figures" / bag.name / "tracking.png").exists()  # the figures found the scenario

    text = path.read_text()
    shutil.rmtree(mine)  # the scenario file is gone
    moved = tmp_path / "elsewhere" / "copy"
    moved.parent.mkdir()
    shutil.move(bag, moved)
    capsys.readouterr()
    assert analyze.main([str(moved), "--out", str(tmp_path / "an")]) == 0
    out = capsys.readouterr().out
    assert _table(out) == printed  # the metrics table the bringup printed, from the bag alone
    assert (tmp_path / "an" / "disturbance.png").exists()
    drawn = sorted((tmp_path / "bags" / "figures" / bag.name).glob("*.png"))
    assert drawn and all(f.read_bytes() == (tmp_path / "an" / f.name).read_bytes() for f in drawn)  # the bringup's workers drew analyze's PNGs

    # what it carries, listed by the mcap reader's summary and by hexrotor-bag info
    with open(next(moved.glob("*.mcap")), "rb") as f:
        summary = make_reader(f).get_summary()
    metas = {m.name for m in summary.metadata_indexes}
    atts = {a.name for a in summary.attachment_indexes}
    assert {"hexrotor", "provenance", "rosbag2", "parameters /position_node", "parameters /attitude_node", "parameters /sim_node"} <= metas
    assert {"scenario/helix_3s.yaml", "parameters/position_node.yaml", "parameters/attitude_node.yaml", "parameters/trajectory_node.yaml"} <= atts
    assert bag_main(["info", str(moved)]) == 0
    info = capsys.readouterr().out
    assert "attachments:" in info and "scenario/helix_3s.yaml (application/yaml" in info and "parameters /position_node" in info
    assert f"command_line: hexrotor-bringup --scenario {path}" in info
    origin = read_origin(moved)
    assert origin.scenario_text == text
    assert origin.node_parameters("attitude_node")["controller"] == "ga_stsmc"

    # flown again from the bag alone, with its parameters: the ROS-free runner
    re = reflight(moved, tmp_path / "re")
    assert Path(re.scenario).read_text() == text
    assert yaml.safe_load(Path(re.params).read_text())["/**/position_node"]["ros__parameters"]["controller"] == "ta_smrc"
    assert runner.main(["--scenario", str(moved), "--position-controller", "pid"]) == 0
    row = _table(capsys.readouterr().out)[2]
    assert row.startswith("| helix_3s | pid | ga_stsmc | ok |")


def test_a_bag_with_another_pair_is_flown_again_with_its_pair(tmp_path, capsys):
    """``--scenario BAG`` takes the bag's parameters (its controller pair), unless told otherwise."""
    w = BagWriter(tmp_path, "b", min_free_bytes=0)
    hover = {"name": "hover_1s", "duration": 1.0, "reference": {"kind": "position", "position": [0, 0, 1]}}
    w.add_attachment("scenario/hover.yaml", yaml.safe_dump(hover).encode())
    w.add_attachment("parameters/position_node.yaml", b"/**/position_node:\n  ros__parameters:\n    controller: smc\n    lockstep: true\n")
    w.add_attachment("parameters/attitude_node.yaml", b"/**/attitude_node:\n  ros__parameters:\n    controller: pid\n")
    w.close()
    assert runner.main(["--scenario", str(w.path)]) == 0
    assert _table(capsys.readouterr().out)[2].startswith("| hover_1s | smc | pid |")
    assert runner.main(["--scenario", str(w.path), "--params", "bounded"]) == 0  # --params wins
    assert _table(capsys.readouterr().out)[2].startswith("| hover_1s | ta_smrc | ga_stsmc |")


def test_bringup_takes_a_bag_as_scenario_with_its_parameters(tmp_path):
    pytest.importorskip("rclpy")
    from hexrotor_control.graph.provenance import scenario_argument
    from hexrotor_control.laws.loops import LoopConfig
    from hexrotor_control.tools.bringup.spec import GraphSpec

    w = BagWriter(tmp_path, "b", min_free_bytes=0)
    w.add_attachment("scenario/hover.yaml", b"name: hover_1s\nduration: 1.0\nreference: {kind: position, position: [0, 0, 1]}\n")
    w.add_attachment("parameters/position_node.yaml", b"/**/position_node:\n  ros__parameters:\n    controller: smc\n    scenario: /gone.yaml\n")
    w.close()
    scenario, params, label = scenario_argument(str(w.path), None)
    spec = GraphSpec(scenario, params=params, preset=label)
    assert spec.nodes() == ["sim_node", "trajectory_node", "position_node", "attitude_node"]
    assert LoopConfig.from_file(spec.params).position["controller"] == "smc"
    assert spec.overrides("position_node")["scenario"] == str(Path(scenario).resolve())  # not the recorded path
    assert "scenario" not in yaml.safe_load(Path(params).read_text())["/**/position_node"]["ros__parameters"]
    assert "the parameters of b" in spec.preset_label
