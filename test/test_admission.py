"""Publisher admission: a node takes its inputs only from the graph's own publishers (hexrotor_control.graph.admission)."""

import time

import pytest

pytest.importorskip("rclpy")


def _spin(ex, until, timeout=10.0):
    end = time.monotonic() + timeout
    while not until() and time.monotonic() < end:
        ex.spin_once(timeout_sec=0.02)
    return until()


@pytest.mark.parametrize("executor", ["events", "single"])
def test_a_foreign_publisher_is_refused_counted_named_and_warned_once(ros_context, executor):
    from rclpy.node import Node
    from sensor_msgs.msg import JointState

    from hexrotor_control.graph.messages import motor_bytes
    from hexrotor_control.graph.node import GraphNode
    from hexrotor_control.graph.process import make_executor
    from hexrotor_control.graph.qos import LOCKSTEP_QOS

    class Receiver(GraphNode):
        def __init__(self, **kw):
            super().__init__("sim_node", **kw)
            self.got = []
            self.declare_inputs(LOCKSTEP_QOS)
            self.guarded_subscription(JointState, "command/motor_speed", self.got.append, LOCKSTEP_QOS, ("attitude_node",), raw=True)

    rx = Receiver(context=ros_context, parameter_overrides=[])
    own, rogue, teleop = (Node(n, context=ros_context) for n in ("attitude_node", "rogue", "teleop"))
    pubs = {n.get_name(): n.create_publisher(JointState, "command/motor_speed", LOCKSTEP_QOS) for n in (own, rogue, teleop)}
    ex = make_executor(executor, ros_context)
    for n in (rx, own, rogue, teleop):
        ex.add_node(n)
    warnings = []
    rx.get_logger().warning = lambda text, **kw: warnings.append(text)
    try:
        assert _spin(ex, lambda: all(p.get_subscription_count() >= 1 for p in pubs.values()))
        for i in range(50):
            for name, pub in pubs.items():
                pub.publish(motor_bytes(i + 1 if name == "attitude_node" else 10_000 + i, [100.0] * 6))
        assert _spin(ex, lambda: len(rx.got) >= 50 and rx.gate.refused.get("/command/motor_speed", {}).get("/rogue", 0) >= 50)
        ex.spin_once(timeout_sec=0.2)
        from hexrotor_control.graph.cdr import read_joint_velocity

        assert [read_joint_velocity(d)[0] for d in rx.got] == list(range(1, 51))  # the graph's own, every one, in order
        refused = rx.gate.refused["/command/motor_speed"]
        assert refused == {"/rogue": 50, "/teleop": 50}, refused
        assert sum("/rogue" in w for w in warnings) == 1 and sum("/teleop" in w for w in warnings) == 1, warnings
        values = {kv.key: kv.value for kv in rx.diagnostic_array(0, "running").status[0].values}
        assert values["refused /command/motor_speed from /rogue"] == "50"
        assert rx.stats()["refused"] == {"/command/motor_speed": {"/rogue": 50, "/teleop": 50}}
    finally:
        ex.shutdown()
        for n in (rx, own, rogue, teleop):
            n.destroy_node()


def test_extra_publishers_admits_a_teleop_node(ros_context):
    from geometry_msgs.msg import PoseStamped
    from rclpy.node import Node
    from rclpy.parameter import Parameter

    from hexrotor_control.graph.node import GraphNode
    from hexrotor_control.graph.process import make_executor
    from hexrotor_control.graph.qos import LOCKSTEP_QOS

    class Goals(GraphNode):
        def __init__(self, **kw):
            super().__init__("trajectory_node", **kw)
            self.got = []
            self.guarded_subscription(PoseStamped, "command/pose", self.got.append, LOCKSTEP_QOS, ())

    rx = Goals(context=ros_context, parameter_overrides=[Parameter("extra_publishers", value="teleop")])
    teleop, other = Node("teleop", context=ros_context), Node("rogue", context=ros_context)
    pubs = [n.create_publisher(PoseStamped, "command/pose", LOCKSTEP_QOS) for n in (teleop, other)]
    ex = make_executor("events", ros_context)
    for n in (rx, teleop, other):
        ex.add_node(n)
    try:
        assert _spin(ex, lambda: all(p.get_subscription_count() >= 1 for p in pubs))
        goal = PoseStamped()
        goal.pose.position.x = 3.0
        for p in pubs:
            p.publish(goal)
        assert _spin(ex, lambda: rx.got and rx.gate.refused)
        assert [m.pose.position.x for m in rx.got] == [3.0] and rx.gate.refused == {"/command/pose": {"/rogue": 1}}
    finally:
        ex.shutdown()
        for n in (rx, teleop, other):
            n.destroy_node()


def test_a_refusal_costs_microseconds():
    """The per-sample decision for a known foreign publisher: a set lookup and a count."""
    from types import SimpleNamespace

    from hexrotor_control.graph.admission import Gate

    node = SimpleNamespace(get_namespace=lambda: "/", get_logger=None, resolve_topic_name=lambda t: "/" + t)
    gate = Gate(node)
    gate.guard("command/motor_speed", ("attitude_node",))
    own, foreign = b"\x01" * 16, b"\x02" * 16
    gate.admitted["command/motor_speed"].add(own)
    gate.foreign["command/motor_speed"][foreign] = "/rogue"
    n = 100_000
    t = time.perf_counter()
    for _ in range(n):
        gate.admits("command/motor_speed", foreign)
    per = (time.perf_counter() - t) / n
    assert gate.refused["/command/motor_speed"]["/rogue"] == n
    assert per < 5e-6, f"{per * 1e6:.2f} us per refused sample"


FLIGHTS = [
    ("valid", ("command/motor_speed",), "lockstep", "--single-process"),
    pytest.param("valid", ("command/motor_speed",), "wall clock", "--multi-process", marks=pytest.mark.attack),
    pytest.param("flood", None, "lockstep", "--multi-process", marks=pytest.mark.attack),
    pytest.param("flood", None, "wall clock", "--single-process", marks=pytest.mark.attack),
]


@pytest.mark.slow
@pytest.mark.parametrize(("kind", "topics", "mode", "layout"), FLIGHTS)
def test_an_intruder_is_refused_and_named_and_the_flight_holds(domain_id, tmp_path, kind, topics, mode, layout):
    """Helix, tuned: within 0.05 m after 2 s, exit 0, the intruder named in the output and the bag's /diagnostics, analyze's table the bringup's."""
    from hexrotor_control.tools.attack.intruder import TOPICS
    from hexrotor_control.tools.attack.table import fly

    f = fly(kind, topics or TOPICS, mode, domain_id, tmp_path, extra=(layout,))
    assert f.code == 0 and f.status == "ok", f.output[-4000:]
    assert f.error <= 0.05, f.table
    assert f.sent > 1000 and f.refused > 1000, (f.sent, f.refused)
    assert f.named_in_output and f.named_in_diagnostics, f.output[-4000:]
    assert f.same_table, f.output[-4000:]


@pytest.mark.slow
def test_lockstep_with_an_intruder_flies_the_flight_without_it(domain_id, run_bringup, tmp_path):
    """Lockstep determinism: the same scenario gives the same table with a valid-looking intruder on the rotor command as without."""
    from hexrotor_control.tools.attack.table import fly, metrics_table

    clean = run_bringup(["--params", "tuned"], timeout=900)
    assert clean.returncode == 0, clean.stderr[-3000:]
    f = fly("valid", ("command/motor_speed",), "lockstep", domain_id, tmp_path)  # (the clean graph is gone: the same domain)
    assert f.code == 0 and f.refused > 0, f.output[-3000:]
    assert f.table == metrics_table(clean.stdout)
