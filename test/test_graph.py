"""The node graph: real nodes in one process on one executor, lockstep sim time."""

import math
import struct

import numpy as np
import pytest

pytestmark = pytest.mark.slow  # every test flies the helix through the node graph
pytest.importorskip("rclpy")
from hexrotor_control.laws.loops import LoopConfig  # noqa: E402
from hexrotor_control.runner.run import simulate  # noqa: E402
from hexrotor_control.tools.bringup.composed import InProcessGraph  # noqa: E402
from hexrotor_control.tools.bringup.monitoring import score  # noqa: E402
from hexrotor_control.tools.bringup.spec import GraphSpec  # noqa: E402
from hexrotor_sim.scenarios.schema import load  # noqa: E402


def fly(ctx, specs, executor="events"):
    """Run the graph to the end; return the topics it had, the monitors' counts and the scores."""
    graph = InProcessGraph(specs, ctx, executor)
    started = []  # the ticks each sim had answered when the start-up was declared over (the figure workers start then)
    try:
        assert graph.spin_until_done(timeout=300, started=lambda: started.append([s.vehicle.tick for s in graph.sims]))
        assert len(started) == 1 and all(t >= 1 for t in started[0]), started
        assert all(t < s.vehicle.tick for t, s in zip(started[0], graph.sims))  # called at the start, not at the end
        topics = {name for name, _ in graph.nodes[0].get_topic_names_and_types()}
        counts = [len(m.by_stamp["odometry"]) for m in graph.monitors]
        return topics, counts, [score(m, s) for m, s in zip(graph.monitors, specs)]
    finally:
        graph.close()


def assert_same_metrics(graph_metrics, runner_metrics, tol=1e-6):
    common = set(graph_metrics) & set(runner_metrics)
    assert len(common) > 20
    for k in sorted(common):
        a, b = graph_metrics[k], runner_metrics[k]
        if math.isnan(a) and math.isnan(b):
            continue
        assert abs(a - b) <= tol * max(1.0, abs(b)), (k, a, b)


def test_helix_through_real_nodes_meets_bounds_and_equals_runner(ros_context):
    spec = GraphSpec("helix", "ta_smrc", "ga_stsmc", "bounded")
    _, _, (res,) = fly(ros_context, [spec])
    m = res.metrics
    assert len(res.series["t"]) == 2500
    assert max(m["pos_max_x"], m["pos_max_y"], m["pos_max_z"]) < 0.05
    assert m["att_max_deg"] < 0.2
    runner = simulate(load("helix"), LoopConfig.from_file("bounded", "ta_smrc", "ga_stsmc"))
    np.testing.assert_allclose(res.series["position"], runner.series["position"], atol=1e-9)
    assert_same_metrics(m, runner.metrics)


def test_lockstep_is_deterministic(ros_context):
    # The monitor keeps each odometry sample's 13 values as read from its bytes (stamp, pose,
    # twist); compared bit for bit (their IEEE bytes). Raw CDR bytes are not compared: Fast CDR
    # leaves alignment padding uninitialised (e.g. the 6 bytes between child_frame_id and the
    # first double), so identical messages can differ there.
    payloads = []
    for _ in range(2):
        spec = GraphSpec("helix", "pid", "pid", "bounded")
        graph = InProcessGraph([spec], ros_context, "single")
        try:
            assert graph.spin_until_done(timeout=300)
            odo = graph.monitors[0].by_stamp["odometry"]
            payloads.append([(k, struct.pack("<13d", *odo[k])) for k in sorted(odo)])
        finally:
            graph.close()
    assert len(payloads[0]) == 2500
    assert payloads[0] == payloads[1]
    assert len({p for _, p in payloads[0]}) > 2000  # the vehicle moved: samples differ


def test_two_vehicles_under_namespaces_do_not_talk(ros_context):
    uav1 = GraphSpec("helix", "ta_smrc", "ga_stsmc", "bounded", namespace="uav1")
    uav2 = GraphSpec("attitude", None, "smc", "bounded", namespace="uav2", publish_clock=False)
    topics, counts, (r1, r2) = fly(ros_context, [uav1, uav2])
    assert {"/uav1/odometry", "/uav2/odometry", "/uav1/command/motor_speed", "/uav2/command/motor_speed"} <= topics
    assert "/odometry" not in topics
    assert "/diagnostics" in topics and "/uav1/diagnostics" not in topics  # absolute: ROS tools read /diagnostics
    assert_same_metrics(r1.metrics, simulate(load("helix"), LoopConfig.from_file("bounded", "ta_smrc", "ga_stsmc")).metrics)
    assert_same_metrics(r2.metrics, simulate(load("attitude"), LoopConfig.from_file("bounded", None, "smc")).metrics)
    # each monitor heard exactly its own vehicle: one odometry message per tick
    assert counts == [2500, 2500]


def test_an_input_wait_expires_at_the_second_check_past_its_limit():
    """A stalled process's timer comes before the input queued meanwhile: the first check past the limit leaves it a cycle to arrive."""
    from hexrotor_control.graph.lockstep import InputWait

    wait = InputWait(0.0)
    wait.arrived()
    assert wait.blocks(False)
    assert not wait.expired()  # past the limit once: the input may be in the queue
    assert not wait.blocks(True) and not wait.expired()  # it was: no failsafe, the tick goes on with it
    assert wait.blocks(False)
    assert not wait.expired() and wait.expired()  # still missing at the next check: absent
    assert wait.absent and not wait.blocks(False)
