"""A flood of refused messages: counted each, logged once per period, cheap (``GraphNode.accept``)."""

import time

import pytest

pytest.importorskip("rclpy")

from hexrotor_control.graph import node as node_module  # noqa: E402
from hexrotor_control.graph.node import DROP_LOG_PERIOD_NS, GraphNode  # noqa: E402


class _Logger:
    def __init__(self) -> None:
        self.lines: list[str] = []

    def warning(self, msg: str, **kwargs) -> None:  # noqa: ANN003
        assert not kwargs  # throttled here, not by rclpy (which inspects the caller's frame on every call)
        self.lines.append(msg)


class _SteadyClock:
    def __init__(self) -> None:
        self.ns = 10**12

    def monotonic_ns(self) -> int:
        return self.ns


@pytest.fixture
def graph_node(ros_context):
    n = GraphNode("drops_test", context=ros_context)
    yield n
    n.destroy_node()


def test_flood_logs_once_per_period(graph_node, monkeypatch):
    log, clock = _Logger(), _SteadyClock()
    monkeypatch.setattr(graph_node, "get_logger", lambda: log)
    monkeypatch.setattr(node_module, "time", clock)
    step = DROP_LOG_PERIOD_NS // 1000
    for i in range(5000):  # five periods' worth of bad samples, 1000 a period
        assert not graph_node.accept("odometry", f"stamp in the future ({i})")
        clock.ns += step
    assert graph_node.dropped == {"odometry": {"stamp in the future": 5000}}
    assert len(log.lines) == 5  # the first, then one per period
    assert log.lines[0].startswith("dropped a message on odometry: stamp in the future (0)")
    assert "(1001 dropped on this topic)" in log.lines[1]
    assert graph_node.accept("odometry", None)  # a good one passes, unlogged
    assert len(log.lines) == 5


def test_flood_is_cheap(graph_node):
    graph_node.accept("odometry", "stamp in the future (warm-up)")  # the one line logged
    n = 5000
    t0 = time.thread_time_ns()
    for _ in range(n):
        graph_node.accept("odometry", "stamp in the future (flood)")
    per_call_us = (time.thread_time_ns() - t0) / n / 1e3
    assert per_call_us < 50.0, per_call_us  # rclpy's throttled call alone took about 500 us
    assert graph_node.dropped["odometry"]["stamp in the future"] == n + 1
