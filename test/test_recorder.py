"""The recorder: nothing lost, two independent readers, killed mid-run, bad output."""

import collections
import os
import signal
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("rclpy")

from hexrotor_control.graph.bag_read import read_metadata, readable_messages, recover  # noqa: E402
from hexrotor_control.graph.provenance import read_origin  # noqa: E402
from hexrotor_control.tools.analysis import bag_metrics  # noqa: E402
from hexrotor_control.tools.bringup.composed import InProcessGraph  # noqa: E402
from hexrotor_control.tools.bringup.report import traffic  # noqa: E402
from hexrotor_control.tools.bringup.spec import GraphSpec  # noqa: E402
from hexrotor_control.tools.cli import analyze  # noqa: E402
from hexrotor_sim import paper_statistics as ps  # noqa: E402
from hexrotor_sim.scenarios.schema import scenario_dir  # noqa: E402

from .layout_paths import plotted_value  # noqa: E402
from .processes import alive, wait_for_pids  # noqa: E402


@pytest.fixture(scope="module")
def helix_bag(tmp_path_factory, module_domain_id):
    """One whole helix run through the real nodes, recorded (module scope: several tests read it)."""
    import rclpy
    from rclpy.context import Context

    out = tmp_path_factory.mktemp("bags")
    ctx = Context()
    rclpy.init(context=ctx, domain_id=module_domain_id)
    spec = GraphSpec("helix", record=str(out), bag_name="helix_run")
    graph = InProcessGraph([spec], ctx)
    try:
        assert graph.spin_until_done(timeout=300)
        stats = graph.stats()
    finally:
        graph.close()
        rclpy.shutdown(context=ctx)
    return out / "helix_run", stats


@pytest.mark.slow
def test_nothing_lost_whole_helix_run(helix_bag):
    bag, stats = helix_bag
    text, same, path = traffic(stats)
    assert Path(path) == bag
    assert same, text
    counts = read_metadata(bag).counts
    published = collections.Counter()
    for st in stats:
        published.update(st.get("published", {}))
    for topic, n in published.items():
        assert counts[topic] == n, topic
    # a tick that waited past the re-send threshold is sent again (and answered again): those
    # copies are published messages too, so the counts above include them; distinct ticks are 2500
    assert counts["/odometry"] >= 2500 and counts["/tf"] == counts["/odometry"]
    run = bag_metrics.read_bag(bag)
    assert len(run.series["t"]) == 2500 and len(np.unique(run.series["t"])) == 2500


@pytest.mark.slow
def test_two_independent_readers_decode_everything(helix_bag):
    from mcap_ros2.reader import read_ros2_messages
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    bag, _ = helix_bag
    meta = read_metadata(bag)
    seen = collections.Counter()
    with AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        for conn, _t, raw in reader.messages():
            reader.deserialize(raw, conn.msgtype)  # rosbags' own CDR parser and msg parser
            seen[conn.topic] += 1
        assert reader.message_count == sum(meta.counts.values())
        assert reader.start_time == meta.start_ns
        assert reader.duration == meta.duration_ns + 1  # rosbags reports end - start + 1
    assert dict(seen) == meta.counts
    decoded = collections.Counter(m.channel.topic for m in read_ros2_messages(str(next(bag.glob("*.mcap")))))
    assert dict(decoded) == meta.counts


@pytest.mark.slow
def test_the_fast_reader_gives_mcaps_messages(helix_bag):
    """bag_metrics.read_bag's record walk (bag_read.raw_messages): the messages, bytes, channels and schemas of mcap's own reader, in its order."""
    from mcap.reader import make_reader

    from hexrotor_control.graph.bag_read import raw_messages

    bag, _ = helix_bag
    mcap_file = next(bag.glob("*.mcap"))
    topics = {"/odometry", "/command/motor_speed", "/command/trajectory", "/debug/attitude/k1"}
    with open(mcap_file, "rb") as f:
        messages = make_reader(f).iter_messages(topics=list(topics), log_time_order=False)
        theirs = [(c.id, c.topic, c.message_encoding, s.name, s.encoding, s.data, m.data) for s, c, m in messages]
    ours = [(c.id, c.topic, c.message_encoding, s.name, s.encoding, s.data, d) for s, c, d in raw_messages(mcap_file, topics)]
    assert len(ours) > 5000 and {t[1] for t in ours} <= topics and ours == theirs


@pytest.mark.slow
def test_mcap_layout_is_rosbag2s(helix_bag):
    from mcap.reader import make_reader

    bag, _ = helix_bag
    info = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert info["version"] == 9 and info["storage_identifier"] == "mcap" and info["ros_distro"] == "jazzy"
    for key in ("duration", "starting_time", "message_count", "topics_with_message_count", "compression_format", "compression_mode",
                "relative_file_paths", "files", "custom_data"):  # fmt: skip
        assert key in info
    odo = next(t for t in info["topics_with_message_count"] if t["topic_metadata"]["name"] == "/odometry")["topic_metadata"]
    assert odo["type"] == "nav_msgs/msg/Odometry" and odo["serialization_format"] == "cdr"
    assert odo["type_description_hash"].startswith("RIHS01_")
    q = odo["offered_qos_profiles"][0]
    assert set(q) == {"history", "depth", "reliability", "durability", "deadline", "lifespan", "liveliness", "liveliness_lease_duration",
                      "avoid_ros_namespace_conventions"}  # fmt: skip
    assert q["reliability"] == "reliable" and q["durability"] == "volatile"
    assert q["history"] in ("unknown", "keep_last", "keep_all")  # history is not carried by DDS discovery: rosbag2 records it the same way
    with open(next(bag.glob("*.mcap")), "rb") as f:
        reader = make_reader(f)
        header, summary = reader.get_header(), reader.get_summary()
        assert header.profile == "ros2"
        assert summary.statistics.message_count == info["message_count"]
        assert summary.statistics.message_start_time == info["starting_time"]["nanoseconds_since_epoch"]
        assert summary.statistics.message_end_time - summary.statistics.message_start_time == info["duration"]["nanoseconds"]
        assert summary.chunk_indexes and all(c.compression == "zstd" for c in summary.chunk_indexes)
        assert all(c.message_index_offsets for c in summary.chunk_indexes)
        schema = next(s for s in summary.schemas.values() if s.name == "nav_msgs/msg/Odometry")
        text = schema.data.decode()
        assert schema.encoding == "ros2msg" and f"{'=' * 80}\nMSG: std_msgs/Header\n" in text and "MSG: geometry_msgs/PoseWithCovariance" in text
        assert text.count("MSG: geometry_msgs/Vector3\n") == 1  # each dependency once
        ch = next(c for c in summary.channels.values() if c.topic == "/odometry")
        assert ch.message_encoding == "cdr" and "offered_qos_profiles" in ch.metadata and ch.metadata["topic_type_hash"].startswith("RIHS01_")


@pytest.mark.slow
def test_analyze_makes_tables_and_figures(helix_bag, tmp_path):
    bag, _ = helix_bag
    assert analyze.main([str(bag), "--out", str(tmp_path)]) == 0
    figs = ("tracking.png", "error_box.png", "attitude_error_box.png", "attitude.png", "gains.png", "trajectory_3d.png")
    for name in ("metrics.md", "metrics.csv", "metrics.json", *figs):
        assert (tmp_path / name).stat().st_size > 0, name
    run = bag_metrics.read_bag(bag)
    assert run.metrics["pos_max_x"] < 0.05 and run.position_controller == "ta_smrc"
    # the paper's statistics, from the bag's whole run
    ex = run.series["pos_error"][:, 0]
    assert (run.metrics["pos_whisker_lo_x"], run.metrics["pos_whisker_hi_x"]) == ps.box_whiskers(ex)
    assert run.metrics["pos_kurtosis_x"] == ps.kurtosis(ex)
    assert run.metrics["att_median_pitch_deg"] == ps.quartiles(np.degrees(run.series["att_error"][:, 1]))[1]


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM, signal.SIGKILL])
def test_recorder_stopped_mid_run(sig, start_bringup, tmp_path):
    out = tmp_path / "bags"
    p = start_bringup(["--scenario", "helix", "--record", str(out), "--bag-name", "cut", "--multi-process"])
    pids = wait_for_pids(p, 5)
    recorder = pids[-1]
    bag = out / "cut"
    end = time.monotonic() + 120
    while time.monotonic() < end:  # mid-run: some chunks are on disk and the run goes on
        files = list(bag.glob("*.mcap"))
        if files and files[0].stat().st_size > 600_000:
            break
        time.sleep(0.05)
    os.kill(recorder, sig)
    p.communicate(timeout=120)
    end = time.monotonic() + 10
    while alive(recorder) and time.monotonic() < end:
        time.sleep(0.1)
    _, channels, messages = readable_messages(next(bag.glob("*.mcap")))
    assert len(messages) > 1000, "the run had been going for seconds"
    if sig == signal.SIGKILL:
        assert not (bag / "metadata.yaml").exists()  # no chance to finish; the chunks are there
        fixed = recover(bag)
        meta = read_metadata(fixed)
        assert sum(meta.counts.values()) == len(messages)
        assert bag_metrics.read_bag(fixed).series["t"].size > 0
        # what made the bag was written at the start, outside the chunks: the kill kept it
        origin = read_origin(fixed)
        assert origin.scenario_text == (scenario_dir() / "helix.yaml").read_text()
        assert origin.summary["scenario"] == "helix" and origin.summary["git_commit"]
        assert origin.node_parameters("position_node")["controller"] == "ta_smrc"
    else:
        meta = read_metadata(bag)  # finished properly: complete and readable
        assert sum(meta.counts.values()) == len(messages)
        from mcap.reader import make_reader

        with open(next(bag.glob("*.mcap")), "rb") as f:
            assert make_reader(f).get_summary().statistics.message_count == len(messages)


SIGINT_PROBE = """
import os, signal, sys
from rclpy.node import Node
from hexrotor_control.graph.process import run_node

class Probe(Node):
    def __init__(self):
        super().__init__("sigint_probe")
        self.create_timer(0.01, self.cb)

    def cb(self):
        os.kill(os.getpid(), signal.SIGINT)
        n = sum(range(200_000))  # Python's SIGINT handler runs during this
        print("callback finished", n, flush=True)

sys.exit(run_node(Probe, [sys.argv[0]]))
"""


SIGINT_IN_CONSTRUCTOR_PROBE = """
import os, signal, sys
from rclpy.node import Node
from hexrotor_control.graph.process import run_node

class Probe(Node):
    def __init__(self):
        super().__init__("sigint_probe")
        os.kill(os.getpid(), signal.SIGINT)  # a user's Ctrl-C while the node is still starting
        sum(range(200_000))
        self.create_timer(0.01, lambda: None)  # fails: the context is shut down
        print("constructed", flush=True)

sys.exit(run_node(Probe, [sys.argv[0]]))
"""


def test_sigint_during_start_up_is_a_clean_stop(processes):
    """SIGINT while a node is still being built (ros2 run, then Ctrl-C at once) exits 0 without a traceback."""
    r = processes.run([sys.executable, "-c", SIGINT_IN_CONSTRUCTOR_PROBE])
    assert r.returncode == 0, r.stdout + r.stderr
    assert "constructed" not in r.stdout and "Traceback" not in r.stderr, r.stdout + r.stderr


def test_sigint_ends_a_node_between_callbacks_never_inside_one(processes):
    """A node process takes SIGINT through rclpy's shutdown: the callback it lands in runs to its end (the recorder's write and count)."""
    r = processes.run([sys.executable, "-c", SIGINT_PROBE])
    assert r.returncode == 0 and "callback finished" in r.stdout, r.stdout + r.stderr
    assert "KeyboardInterrupt" not in r.stderr, r.stderr


@pytest.mark.slow
def test_wall_clock_recorder_stalled_mid_flight_loses_nothing(start_bringup, tmp_path):
    """--real-time: the recorder stopped for 0.4 s mid-flight (a disk stall) is re-sent what it missed from the writers' history."""
    from hexrotor_control.tools.bench.measuring import scenario_file

    out = tmp_path / "bags"
    args = ["--scenario", scenario_file(tmp_path, 3.0), "--real-time", "--record", str(out), "--bag-name", "stall", "--no-figures"]
    p = start_bringup([*args, "--multi-process"])
    recorder = wait_for_pids(p, 5)[-1]
    err = []
    while not any("flying" in line for line in err) and p.poll() is None:
        err.append(p.stderr.readline())
    time.sleep(0.5)  # into the flight
    os.kill(recorder, signal.SIGSTOP)
    time.sleep(0.4)  # 100 samples of every 250 Hz topic; the writers keep 250
    os.kill(recorder, signal.SIGCONT)
    stdout, rest = p.communicate(timeout=120)
    assert p.returncode == 0 and "MISMATCH" not in stdout, stdout + "".join(err) + rest
    # the stop hit a flight in progress (published == recorded is the MISMATCH check above)
    assert read_metadata(out / "stall").counts["/command/motor_speed"] >= 0.9 * 750


@pytest.mark.slow
def test_recorder_starved_over_the_end_of_a_multiprocess_flight_loses_nothing(start_bringup, tmp_path):
    """--multi-process: the recorder stopped for 3 s from early in the flight to past its end (a loaded machine) still holds every message.

    The sim ends its process at the end of the scenario and the other nodes are stopped before
    the recorder: each waits for its readers' acknowledgements before it leaves, and the
    recorder, told what they published, finishes the bag once it holds all of it.
    """
    from hexrotor_control.tools.bench.measuring import scenario_file

    out = tmp_path / "bags"
    p = start_bringup(["--scenario", scenario_file(tmp_path, 0.4), "--multi-process", "--record", str(out), "--bag-name", "starved", "--no-figures"])
    recorder = wait_for_pids(p, 5)[-1]
    err = []
    while not any("flying" in line for line in err) and p.poll() is None:
        err.append(p.stderr.readline())
    os.kill(recorder, signal.SIGSTOP)
    time.sleep(3.0)  # the 0.4 s flight ends meanwhile: the sim's process leaves, the graph is stopped
    os.kill(recorder, signal.SIGCONT)
    stdout, rest = p.communicate(timeout=120)
    assert p.returncode == 0 and "MISMATCH" not in stdout, stdout + "".join(err) + rest
    assert read_metadata(out / "starved").counts["/odometry"] >= 100


@pytest.mark.parametrize(
    "setup, message",
    [
        ("unwritable", "not writable"),
        ("file", "not a directory"),
        ("full", "not enough free space"),
    ],
)
def test_bad_output_is_a_clear_error_at_start(setup, message, tmp_path, run_node):
    target = tmp_path / "out"
    args = []
    if setup == "unwritable":
        target.mkdir()
        target.chmod(0o500)
        if os.access(target, os.W_OK):  # root ignores permissions: use a path under a file instead
            target = tmp_path / "afile" / "out"
            (tmp_path / "afile").write_text("")
            message = "cannot create output directory"
    elif setup == "file":
        target.write_text("")
    else:
        args = ["-p", "min_free_mb:=1e9"]
    r = run_node("recorder_node", ["--ros-args", "-p", f"output_dir:={target}", *args])
    assert r.returncode == 2
    assert message in r.stderr and "Traceback" not in r.stderr, r.stderr


@pytest.mark.slow
def test_foxglove_layout_paths_resolve_on_a_bag(helix_bag):
    from mcap_ros2.reader import read_ros2_messages

    from hexrotor_control.tools.analysis.foxglove_layout import layout, plotted_paths

    bag, _ = helix_bag
    first = {}
    for m in read_ros2_messages(str(next(bag.glob("*.mcap")))):
        first.setdefault(m.channel.topic, m.ros_msg)
    doc = layout()
    assert "/tf" in first and "/reference_path" in first  # what the 3D panel shows
    for path in plotted_paths(doc):
        assert isinstance(plotted_value(first, path), float), path


def test_a_node_started_ahead_of_need_exits_cleanly_without_its_arguments(run_node):
    """``--args-on-stdin`` (the bringup's early recorder): no arguments on stdin (the bringup stopped first) is a clean exit, nothing recorded."""
    r = run_node("recorder_node", ["--args-on-stdin"], timeout=120, input="")
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr


def test_a_stop_with_the_published_counts_finishes_the_bag_once_it_holds_them(ros_context, tmp_path):
    """The bringup's stop: the counts it wrote end the drain as soon as the bag holds them; the stats file comes once the bag is complete."""
    import json

    from hexrotor_control.graph.nodes.recorder_node import RecorderNode

    counts, stats = tmp_path / "stop.json", tmp_path / "stats.json"
    args = ["--ros-args", "-p", f"output_dir:={tmp_path}", "-p", "bag_name:=b", "-p", f"stop_counts_file:={counts}", "-p", f"stats_file:={stats}"]
    node = RecorderNode(context=ros_context, cli_args=args)
    try:
        node.recorded.update({"/odometry": 3, "/tf": 3})
        node._last_message = time.monotonic() - 60  # a long quiet spell (a starved recorder): only the counts end the drain
        counts.write_text(json.dumps({"/odometry": 4, "/rosout": 7}))  # /rosout is not recorded: not waited for
        node.request_stop()
        assert node.exit_code is None  # one odometry message still on its way
        node.recorded["/odometry"] += 1
        node._discover()
        assert node.exit_code == 0
        node.write_stats()
        assert not stats.exists()  # not before the bag is complete
    finally:
        node.destroy_node()
    assert (tmp_path / "b" / "metadata.yaml").exists() and json.loads(stats.read_text())["recorded"]["/odometry"] == 4
