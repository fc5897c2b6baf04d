"""Live Foxglove: foxglove_node serves the graph's topics over the Foxglove WebSocket protocol."""

import time

import pytest

pytest.importorskip("rclpy")
pytest.importorskip("foxglove")
pytest.importorskip("websockets")
from mcap_ros2._dynamic import generate_dynamic  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402

from hexrotor_control.graph.bag import schema_text  # noqa: E402
from hexrotor_control.graph.messages import odometry_bytes  # noqa: E402
from hexrotor_control.graph.process import make_executor  # noqa: E402
from hexrotor_control.graph.qos import LOCKSTEP_QOS  # noqa: E402
from hexrotor_control.tools.bench.foxglove_client import FoxgloveClient as Client  # noqa: E402

from .layout_paths import plotted_value  # noqa: E402


def decode(channel, payload):
    """A message decoded with the advertised schema only (mcap-ros2-support's dynamic decoder)."""
    assert channel["encoding"] == "cdr" and channel["schemaEncoding"] == "ros2msg"
    return generate_dynamic(channel["schemaName"], channel["schema"])[channel["schemaName"].replace("/msg/", "/")](payload)


def test_foxglove_node_serves_odometry_with_the_bags_schema_and_sim_time(ros_context):
    from rclpy.node import Node

    from hexrotor_control.graph.nodes.foxglove_node import FoxgloveNode

    fox = FoxgloveNode(context=ros_context, cli_args=["--ros-args", "-p", "port:=0"])
    probe = Node("probe", context=ros_context)
    odom = probe.create_publisher(Odometry, "odometry", LOCKSTEP_QOS)  # as the lockstep sim publishes it
    ex = make_executor("single", ros_context)
    ex.add_node(fox)
    ex.add_node(probe)
    client = None
    try:
        assert fox.port > 0 and fox.url == f"ws://localhost:{fox.port}"
        client = Client(fox.url)
        end = time.monotonic() + 20
        while "/odometry" not in client.channels and time.monotonic() < end:
            ex.spin_once(timeout_sec=0.02)
            client.poll()
        ch = client.channels["/odometry"]
        assert ch["schema"] == schema_text("nav_msgs/msg/Odometry")  # exactly the bag's schema
        assert ch["schemaName"] == "nav_msgs/msg/Odometry"
        client.subscribe("/odometry")
        end = time.monotonic() + 20
        sent = []
        k = 0
        while len(client.messages) < 5 and time.monotonic() < end:
            data = odometry_bytes(k * 4_000_000, [1.0, 2.0, 3.0 + k], [0.0] * 3, [0.0, 0.0, 0.0, 1.0], [0.0] * 3)
            odom.publish(data)
            sent.append(data)
            k += 1
            for _ in range(3):
                ex.spin_once(timeout_sec=0.01)
                client.poll()
        assert len(client.messages) >= 5
        topic, log_time, payload, _ = client.messages[-1]
        assert topic == "/odometry" and payload in sent  # the publisher's CDR bytes as published
        msg = decode(ch, payload)
        i = sent.index(payload)
        assert log_time == i * 4_000_000  # log time = header stamp (sim time)
        assert (msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec) == log_time
        assert msg.pose.pose.position.z == pytest.approx(3.0 + i) and msg.child_frame_id == "base_link"
        assert "/tf" in client.channels  # made from odometry, as in the bag
    finally:
        if client is not None:
            client.close()
        ex.shutdown()
        fox.destroy_node()
        probe.destroy_node()


@pytest.mark.slow
def test_bringup_real_time_with_foxglove_streams_odometry_at_250_hz(start_bringup, tmp_path):
    """``hexrotor-bringup --real-time --foxglove PORT``: a client sees the flight's odometry, every tick, as it flies."""
    import re
    import threading

    from hexrotor_control.tools.analysis.foxglove_layout import layout, plotted_paths
    from hexrotor_control.tools.bench.measuring import scenario_file

    path = scenario_file(tmp_path, 3.0)
    args = ["--scenario", path, "--real-time", "--foxglove", "0"]
    args.append("--multi-process")
    args.append("--no-pin-cpus")  # a test beside others: leave the CPUs to the scheduler
    p = start_bringup(args)
    url = []
    lines = []

    def read_err():
        for line in p.stderr:
            lines.append(line)
            m = re.search(r"serving every topic live on (ws://\S+)", line)
            if m:
                url.append(m.group(1))

    reader = threading.Thread(target=read_err, daemon=True)
    reader.start()
    client = None
    try:
        end = time.monotonic() + 120
        while not url and time.monotonic() < end and p.poll() is None:
            time.sleep(0.05)
        assert url, "".join(lines)
        client = Client(url[0])
        client.watch_all(end)  # every channel, as Foxglove with the layout open subscribes to what it shows
        for _ in range(50):  # what is still on its way
            client.poll(0.02)
    finally:
        if client is not None:
            client.close()
        out, _ = p.communicate(timeout=60)
    assert p.returncode == 0, "".join(lines)
    assert "wall clock" in out
    odo = [m for m in client.messages if m[0] == "/odometry"]
    stamps = sorted({m[1] for m in odo})
    assert stamps, "".join(lines)
    # a viewer joins a flight under way (the graph never waits for it): from the first sample it
    # got to the end, it has the 250 Hz stream (the SDK drops the oldest for a client that falls far behind)
    expected = (stamps[-1] - stamps[0]) // 4_000_000 + 1
    assert len(stamps) >= 0.9 * expected and expected >= 0.5 * 750, (len(stamps), expected)
    assert all(s % 4_000_000 == 0 for s in stamps) and stamps[-1] >= 2.9e9  # sim-time stamps on the 4 ms grid
    first = {}
    for m in odo:
        if m[1] > 0:  # tick 0 is re-sent until the graph answers it; real time runs from there
            first.setdefault(m[1], m[3])
    arrivals = sorted(first.values())
    span = arrivals[-1] - arrivals[0]
    rate = (len(arrivals) - 1) / span
    print(f"odometry over the WebSocket: {len(arrivals)} ticks in {span:.2f} s of wall time, {rate:.0f} Hz")
    assert 150 < rate < 400  # real time: ~250 Hz, not a burst at the end
    msg = decode(client.channels["/odometry"], odo[-1][2])
    assert msg.header.frame_id == "world" and abs(msg.pose.pose.position.z) > 0.1
    # the shipped layout works on the live connection as on a bag: every path it plots resolves
    first = {}
    for topic, _, payload, _ in client.messages:
        if topic not in first:
            first[topic] = decode(client.channels[topic], payload)
    assert "/tf" in first and "/reference_path" in first  # what the 3D panel shows
    for path_ in plotted_paths(layout()):
        assert isinstance(plotted_value(first, path_), float), path_


@pytest.mark.slow
def test_lockstep_graph_with_foxglove_records_every_message_and_serves_them(ros_context, tmp_path):
    """A viewer beside the recorder: the bag still holds every published message (the writers wait for both readers)."""
    from hexrotor_control.tools.bench.measuring import scenario_file
    from hexrotor_control.tools.bringup.composed import InProcessGraph
    from hexrotor_control.tools.bringup.report import traffic
    from hexrotor_control.tools.bringup.spec import GraphSpec

    spec = GraphSpec(scenario_file(tmp_path, 2.0), record=str(tmp_path / "bags"), bag_name="b", foxglove=0)
    assert spec.nodes()[-1] == "foxglove_node" and spec.overrides("position_node")["viewers"] == 1
    graph = InProcessGraph([spec], ros_context)
    try:
        assert graph.spin_until_done(timeout=300)
        stats = graph.stats()
        fox = next(n for n in graph.nodes if n.get_name() == "foxglove_node")
        assert {"/odometry", "/tf", "/command/motor_speed"} <= set(fox.channels)  # it served them (no client: nothing forwarded)
    finally:
        graph.close()
    text, same, _ = traffic(stats)
    assert same, text
