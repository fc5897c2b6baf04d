"""Input checks and emulated link faults. No ROS import.

Two pieces the nodes wrap around the control loops (``docs/reliability.md``; the third, the
failsafes, is :mod:`hexrotor_control.laws.failsafe`):

* **checks**: each incoming message is read field by field (works on rclpy messages and on
  messages decoded from a bag alike); a check returns ``None`` for a good message or the
  reason it is bad (non-finite, non-unit quaternion, wrong frame, out of range, stamp from
  the future or far past). A bad message never reaches a control law.
* :class:`Link`: the scenario's ``message_faults`` (drop with a probability, fixed delay) as
  seen by a receiver. Drops are a deterministic function of the topic, seed and stamp, so
  lockstep runs stay reproducible and every receiver of a topic loses the same samples.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from hexrotor_control.graph.series import odometry_values
from hexrotor_control.laws.failsafe import INPUT_PARAMS, NS_PER_S
from hexrotor_control.laws.params import resolve


# ------------------------------------------------------------------------ checks
def _finite(values: Iterable[float]) -> bool:
    try:
        return all(map(math.isfinite, values))
    except TypeError:
        return False


def _norm(values: Sequence[float]) -> float:
    return math.hypot(*values)


def _vec(v: Any) -> tuple[float, float, float]:
    return (v.x, v.y, v.z)


def _quat(q: Any) -> tuple[float, float, float, float]:
    return (q.x, q.y, q.z, q.w)


def _vector_problem(name: str, v: Sequence[float], limit: float) -> str | None:
    if not _finite(v):
        return f"non-finite {name}"
    if _norm(v) > limit:
        return f"{name} out of range (|{name}| > {limit:g})"
    return None


def _quaternion_problem(q: Sequence[float], tol: float) -> str | None:
    if not _finite(q):
        return "non-finite quaternion"
    if abs(_norm(q) - 1.0) > tol:
        return f"non-unit quaternion (|q| = {_norm(q):.6g})"
    return None


def _frame_problem(frame_id: str, expected: str, field: str = "frame_id") -> str | None:
    if frame_id != expected:
        return f"{field} {frame_id!r} (expected {expected!r})"
    return None


def stamp_problem(stamp_ns: int, now_ns: int | None, limits: dict[str, Any]) -> str | None:
    """Reason a stamp is refused against the receiver's clock (``None`` = no clock yet)."""
    if now_ns is None or now_ns <= 0:
        return None
    if stamp_ns > now_ns + limits["future_tolerance"] * NS_PER_S:
        return f"stamp from the future ({(stamp_ns - now_ns) / NS_PER_S:.3f} s ahead)"
    if limits["max_age"] > 0 and stamp_ns < now_ns - limits["max_age"] * NS_PER_S:
        return f"stamp from the far past ({(now_ns - stamp_ns) / NS_PER_S:.3f} s old)"
    return None


def odometry_values_problem(frame_id: str, child_frame_id: str, v: Sequence[float], limits: dict[str, Any], world: str, body: str) -> str | None:
    """Reason an odometry sample (frames and :func:`~hexrotor_control.graph.series.odometry_values`) is refused, or None."""
    if frame_id == world and child_frame_id == body and len(v) == 13 and _finite(v):  # the good sample (every node, every sample): the bounds at once
        x, y, z, qx, qy, qz, qw, vx, vy, vz, wx, wy, wz = v
        if (
            math.hypot(x, y, z) <= limits["max_position"]
            and abs(math.hypot(qx, qy, qz, qw) - 1.0) <= limits["quaternion_tolerance"]
            and math.hypot(vx, vy, vz) <= limits["max_speed"]
            and math.hypot(wx, wy, wz) <= limits["max_body_rate"]
        ):
            return None
    return (  # the reason, in the order of the checks
        _frame_problem(frame_id, world)
        or _frame_problem(child_frame_id, body, "child_frame_id")
        or _vector_problem("position", v[0:3], limits["max_position"])
        or _quaternion_problem(v[3:7], limits["quaternion_tolerance"])
        or _vector_problem("velocity", v[7:10], limits["max_speed"])
        or _vector_problem("angular velocity", v[10:13], limits["max_body_rate"])
    )


def odometry_problem(m: Any, limits: dict[str, Any], world: str, body: str) -> str | None:
    """Reason an Odometry message is refused, or None."""
    return odometry_values_problem(m.header.frame_id, m.child_frame_id, odometry_values(m), limits, world, body)


def trajectory_problem(m: Any, limits: dict[str, Any], world: str) -> str | None:
    """Reason a MultiDOFJointTrajectory reference is refused, or None (its first point is used)."""
    bad = _frame_problem(m.header.frame_id, world)
    if bad:
        return bad
    if not m.points or not m.points[0].transforms:
        return "empty trajectory (no point or no transform)"
    pt = m.points[0]
    tf = pt.transforms[0]
    bad = _vector_problem("position", _vec(tf.translation), limits["max_position"]) or _quaternion_problem(_quat(tf.rotation), limits["quaternion_tolerance"])
    if bad:
        return bad
    if pt.velocities:
        v = pt.velocities[0]
        bad = _vector_problem("velocity", _vec(v.linear), limits["max_speed"]) or _vector_problem("yaw rate", _vec(v.angular), limits["max_body_rate"])
    if not bad and pt.accelerations:
        bad = _vector_problem("acceleration", _vec(pt.accelerations[0].linear), limits["max_acceleration"])
    return bad


def attitude_setpoint_problem(m: Any, limits: dict[str, Any], world: str, tilt_max: float) -> str | None:
    """Reason a QuaternionStamped attitude setpoint is refused, or None."""
    q = _quat(m.quaternion)
    bad = _frame_problem(m.header.frame_id, world) or _quaternion_problem(q, limits["quaternion_tolerance"])
    if bad:
        return bad
    x, y, z, w = (c / _norm(q) for c in q)
    cos_tilt = 1.0 - 2.0 * (x * x + y * y)  # body z . world z
    if cos_tilt < math.cos(tilt_max):
        return f"setpoint tilt {math.degrees(math.acos(max(-1.0, min(1.0, cos_tilt)))):.1f} deg above {math.degrees(tilt_max):.1f} deg"
    return None


def thrust_problem(m: Any, body: str, max_thrust: float) -> str | None:
    """Reason a Vector3Stamped collective thrust setpoint (z, N) is refused, or None."""
    bad = _frame_problem(m.header.frame_id, body)
    if bad:
        return bad
    v = _vec(m.vector)
    if not _finite(v):
        return "non-finite thrust"
    if not 0.0 <= v[2] <= max_thrust:
        return f"thrust {v[2]:.6g} N outside [0, {max_thrust:.6g}] N"
    return None


def rotor_speeds_problem(v: Sequence[float], n: int = 6) -> str | None:
    """Reason a rotor command's speeds (a JointState's ``velocity``) are refused, or None (the range is the plant's to clamp)."""
    if len(v) != n:
        return f"{len(v)} rotor speeds (expected {n})"
    if not _finite(v):
        return "non-finite rotor speed"
    return None


def pose_problem(m: Any, limits: dict[str, Any], world: str) -> str | None:
    """Reason a PoseStamped goal is refused, or None (an all-zero quaternion means 'keep yaw')."""
    q = _quat(m.pose.orientation)
    bad = _frame_problem(m.header.frame_id, world) if m.header.frame_id else None
    bad = bad or _vector_problem("position", _vec(m.pose.position), limits["max_position"])
    if bad or q == (0.0, 0.0, 0.0, 0.0):
        return bad
    return _quaternion_problem(q, limits["quaternion_tolerance"])


def input_limits(values: dict[str, Any] | None = None) -> dict[str, Any]:
    """Checked input limits (defaults overlaid with ``values``)."""
    return resolve(INPUT_PARAMS, values, "inputs")


def safe_rotor_command(w: Sequence[float] | np.ndarray, w_max: float) -> list[float] | None:
    """``w`` clipped to ``[0, w_max]`` as six floats, or None when it is not six finite numbers.

    Plain floats: numpy's ``isfinite``, ``all``, ``maximum`` and ``minimum`` on six numbers cost
    more than the clipping, and the rotor command is packed from floats anyway (once per tick).
    """
    w = np.asarray(w, dtype=float)
    if w.shape != (6,):
        return None
    speeds = w.tolist()
    if not _finite(speeds):
        return None
    return [min(max(x, 0.0), w_max) for x in speeds]


# ------------------------------------------------------------------ link faults
def _unit_hash(*keys: int) -> float:
    """Deterministic uniform number in [0, 1) from integers (splitmix64)."""
    x = 0x9E3779B97F4A7C15
    for k in keys:
        x = (x ^ (k & 0xFFFFFFFFFFFFFFFF)) & 0xFFFFFFFFFFFFFFFF
        x = (x + 0x9E3779B97F4A7C15) & 0xFFFFFFFFFFFFFFFF
        z = x
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & 0xFFFFFFFFFFFFFFFF
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & 0xFFFFFFFFFFFFFFFF
        x = z ^ (z >> 31)
    return (x >> 11) / float(1 << 53)


def _topic_key(topic: str) -> int:
    return int.from_bytes(topic.encode()[:8].ljust(8, b"\0"), "little") ^ len(topic)


class Link:
    """One topic as its receiver sees it under the scenario's message faults.

    Parameters
    ----------
    topic : str
        Relative topic name (``odometry``, ``command/trajectory``, ...).
    faults : sequence
        Entries of the scenario's ``message_faults`` (objects with ``topic``, ``drop``,
        ``delay``, ``start``, ``end``, ``seed``); those of other topics are ignored.
    also : sequence of str
        More topics whose faults act on this one (the two halves of a setpoint).

    Notes
    -----
    A sample stamped ``s`` is lost when ``hash(seed, topic, s) < drop`` and is otherwise
    visible from receiver time ``s + delay``; ``start <= s < end`` selects the faults that
    act on it. :meth:`offer` takes every sample; :meth:`latest` gives the newest visible one.
    """

    def __init__(self, topic: str, faults: Sequence[Any] = (), also: Sequence[str] = ()) -> None:
        self.topic = topic
        self.faults = [f for f in faults if f.topic == topic or f.topic in also]
        self._key = _topic_key(topic)
        self._queue: deque[tuple[int, int, Any]] = deque()  # (visible_ns, stamp_ns, payload)
        self._last_offered: int | None = None
        self.current: tuple[int, Any] | None = None
        self.dropped = 0

    def _fate(self, stamp_ns: int) -> int | None:
        """Delay (ns) of a sample, or None when it is lost."""
        delay = 0
        t = stamp_ns / NS_PER_S
        for f in self.faults:
            if f.start <= t and (f.end is None or t < f.end):
                if f.drop > 0.0 and _unit_hash(f.seed, self._key, stamp_ns) < f.drop:
                    return None
                delay = max(delay, round(f.delay * NS_PER_S))
        return delay

    def offer(self, stamp_ns: int, payload: Any) -> None:
        """A sample arrived (a re-sent stamp is ignored)."""
        if self._last_offered is not None and stamp_ns <= self._last_offered:
            return
        self._last_offered = stamp_ns
        delay = self._fate(stamp_ns) if self.faults else 0
        if delay is None:
            self.dropped += 1
            return
        self._queue.append((stamp_ns + delay if delay else -1, stamp_ns, payload))  # undelayed: visible at once

    def latest(self, now_ns: int) -> tuple[int, Any] | None:
        """Newest sample visible at ``now_ns`` as ``(stamp_ns, payload)``, None before the first."""
        q = self._queue
        while q and q[0][0] <= now_ns:
            _, stamp, payload = q.popleft()
            if self.current is None or stamp > self.current[0]:
                self.current = (stamp, payload)
        return self.current

    def age(self, now_ns: int) -> float:
        """Seconds since the newest visible sample was stamped (inf before the first)."""
        return sample_age(self.latest(now_ns), now_ns)


def sample_age(sample: tuple[int, Any] | None, now_ns: int) -> float:
    """Seconds from the stamp of ``sample`` (``(stamp_ns, payload)`` as :meth:`Link.latest` gives it) to ``now_ns`` (inf for None)."""
    return math.inf if sample is None else (now_ns - sample[0]) / NS_PER_S
