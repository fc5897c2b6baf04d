"""Reliability on the wall clock: start, watchdog, tick cache, timer firing, late commands."""

import time

import numpy as np
import pytest

pytest.importorskip("rclpy")

from rclpy.time import Time as RclTime  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402

from hexrotor_control.graph.messages import setpoint_msgs, to_msg_time  # noqa: E402
from hexrotor_control.laws.types import AttitudeSetpoint  # noqa: E402
from hexrotor_control.tools.bringup.composed import InProcessGraph  # noqa: E402
from hexrotor_control.tools.bringup.monitoring import score  # noqa: E402
from hexrotor_control.tools.bringup.spec import GraphSpec  # noqa: E402
from test.test_reliability import TICK, Bus, _scenario_file, hover_odometry  # noqa: E402


# ------------------------------------------------------------ wall clock
@pytest.mark.slow
def test_wall_clock_starts_with_the_controllers_and_tracks(ros_context, tmp_path):
    """Wall clock: time starts once the controllers listen, and every tick gets a control update."""
    sc = _scenario_file(tmp_path, "helix_short", 4.0, [])
    spec = GraphSpec(sc, "ta_smrc", "ga_stsmc", "bounded", lockstep=False)
    graph = InProcessGraph([spec], ros_context)
    try:
        assert graph.spin_until_done(60)
        mon = graph.monitors[0]
        res = score(mon, spec)
        assert mon.ticks() >= 0.95 * 1000 and not mon.failsafes()
        assert res.ok and max(res.metrics[f"pos_max_{a}"] for a in "xyz") < 0.15 and res.metrics["att_max_deg"] < 10.0, res.metrics
    finally:
        graph.close()


def test_wall_clock_watchdog_engages_the_odometry_failsafe_when_samples_stop(ros_context):
    bus = Bus(ros_context, ["attitude_node"], lockstep=False)
    att = bus.nodes["attitude_node"]
    clock = att.get_clock()
    q, th = setpoint_msgs(0, AttitudeSetpoint(0.0, 0.0, 0.0, 12.7))
    att._on_attitude(q)
    att._on_thrust(th)
    try:
        for k in range(10):  # odometry drives the loop
            att._on_odometry(hover_odometry(k * TICK))
        assert len(bus.sent["command/motor_speed"]) == 10
        for k in range(10, 60):  # the clock goes on, no odometry: the watchdog computes
            clock.set_ros_time_override(RclTime(nanoseconds=k * TICK))
            att._watchdog()
        assert att.failsafe.mode == "odometry_lost"
        last = np.asarray(bus.sent["command/motor_speed"][-1].velocity)
        assert np.ptp(last) == 0.0 and last[0] == att.failsafe.open_loop_speed
        # one watchdog update, at the first clock tick with the odometry older than failsafe.odometry_timeout (0.1 s)
        assert len(bus.sent["command/motor_speed"]) == 11 and att.failsafe.since_ns == 35 * TICK  # 140 ms - 36 ms > 0.1 s
    finally:
        bus.close()


def test_tick_cache_replays_only_a_re_sent_tick():
    """A second input after a tick is answered (a reference before the next odometry) must not publish the answer again."""
    from hexrotor_control.graph.lockstep import TickCache

    sent: list[str] = []

    class Pub:
        def publish(self, msg: str) -> None:
            sent.append(msg)

    cache = TickCache(period_ns=20)
    assert cache.pending(0) and not cache.pending(5)  # off the grid
    cache.answer(0, [(Pub(), "answer 0")])
    assert sent == ["answer 0"]
    assert not cache.pending(0) and cache.pending(20)
    assert sent == ["answer 0"]  # pending never replays
    assert not cache.due(0)  # the sim re-sent tick 0: replayed
    assert sent == ["answer 0", "answer 0"]
    assert cache.due(20) and sent == ["answer 0", "answer 0"]


def test_wall_clock_timer_firing_counts_for_its_own_tick_until_three_quarters_late():
    from hexrotor_control.graph.nodes.sim_node import due_tick

    p = 0.004
    assert [due_tick(10 * p + d, p) for d in (-0.0011, -0.0001, 0.0, 0.0026, 0.0029)] == [9, 10, 10, 10, 10]
    assert due_tick(10 * p + 0.0031, p) == 11  # a whole tick behind: caught up


def test_wall_clock_late_command_is_waited_for_within_the_grace_then_held(ros_context):
    """A command that misses its timer firing: the tick waits for it (its odometry goes out late); past the grace the plant holds the last one."""
    bus = Bus(ros_context, ["sim_node"], lockstep=False)
    sim = bus.nodes["sim_node"]
    period = sim.vehicle.period
    hover = sim.vehicle.plant.command.tolist()

    def command(k):
        msg = JointState(velocity=hover)
        msg.header.stamp = to_msg_time(k * TICK)
        sim._on_command(msg)

    def timer_fires(k):  # the tick timer, k periods after the start
        sim.wall_start = time.monotonic() - k * period
        sim._wall_tick()

    def out():
        return [RclTime.from_msg(m.header.stamp).nanoseconds // TICK for m in bus.sent["odometry"]]

    try:
        sim._start()
        command(0)  # tick 0 answered: time runs, tick 1 is integrated ahead of its timer
        timer_fires(1)
        assert out()[-1] == 1 and sim.vehicle.stamp_ns == TICK
        timer_fires(2)  # tick 1's command is not in yet: tick 2 waits for it
        assert out()[-1] == 1 and sim._waiting is not None
        timer_fires(2)  # a second firing while waiting changes nothing
        assert out()[-1] == 1
        command(1)  # within the grace: integrated with its own command, tick 2 goes out now
        assert out()[-1] == 2 and sim._waiting is None
        assert sim.waits.n == 1 and sim.late_commands == 0
        timer_fires(3)
        assert out()[-1] == 2 and sim._waiting is not None
        sim._grace_over()  # the grace is over: tick 2 is integrated with the command held, tick 3 goes out
        assert out()[-1] == 3 and sim.late_commands == 1 and sim.waits.n == 1
        assert sim.vehicle.stamp_ns == 3 * TICK  # nothing integrated ahead of tick 3's command
        command(2)  # the late one, after all: too late to be this tick's
        assert sim.vehicle.stamp_ns == 3 * TICK and out()[-1] == 3
        command(3)
        timer_fires(4)
        assert out()[-1] == 4 and sim.late_commands == 1
        sim._grace = 0.0  # no grace: a late command is held at once
        timer_fires(5)
        assert out()[-1] == 5 and sim.late_commands == 2 and sim._waiting is None
        t = sim.timing()
        assert t["waited_ticks"] == 1 and t["late_commands"] == 2
        assert t["timer_late"]["n"] == 5 and t["timer_late"]["max_us"] < 0.5 * period * 1e6  # every firing but the one while waiting
    finally:
        bus.close()
