"""The graph's per-tick messages in CDR, packed and read with :mod:`struct`. No ROS import.

The 250 Hz traffic (odometry out of the sim, the rotor command and the attitude telemetry
back) costs more in rclpy's message objects than in the control laws: building an
Odometry from its bytes constructs a dozen nested Python objects and checks every field
on assignment (about 85 us on this machine, hot), and a publish first converts the object
to C. The nodes therefore publish the bytes of these messages (rclpy publishes ``bytes``
as a serialized message) and take their odometry and rotor commands as bytes
(``raw=True``), through the fixed layouts below.

Layout: the encapsulation header (``00 01 00 00``: little-endian CDR, what Fast DDS writes
on x86 and ARM; a big-endian sample is refused with :class:`DecodeError`), then the fields in order, each
primitive aligned to its size from the start of the payload; a string is its length
(NUL included), its bytes and the NUL; a sequence its count and its elements; the sample's
length is a multiple of 4. The tests check every writer against the bytes Fast DDS delivers
for the same message (length, and rclpy reading them back as that message), and every
reader on the bytes of ``rclpy.serialization.serialize_message``.

What a reader returns has the attribute paths of the ROS message (``m.header.stamp.sec``,
``m.pose.pose.position.x``, ``m.velocity``), so the checks and conversions that read
messages (:mod:`hexrotor_control.safety`, :mod:`hexrotor_control.series`) take either.
"""

from __future__ import annotations

import struct
from collections.abc import Sequence

NS_PER_S = 1_000_000_000
_LE_HEADER = b"\x00\x01\x00\x00"


class DecodeError(ValueError):
    """Bytes that are not a sample of the expected message type."""


# ---------------------------------------------------------------- light views
class _Fields:
    __slots__ = ()

    def __repr__(self) -> str:
        return f"{type(self).__name__}({', '.join(f'{k}={getattr(self, k)!r}' for k in self.__slots__)})"


class Time(_Fields):
    """builtin_interfaces/Time."""

    __slots__ = ("sec", "nanosec")

    def __init__(self, sec: int, nanosec: int) -> None:
        self.sec, self.nanosec = sec, nanosec


class Header(_Fields):
    """std_msgs/Header."""

    __slots__ = ("stamp", "frame_id")

    def __init__(self, stamp: Time, frame_id: str) -> None:
        self.stamp, self.frame_id = stamp, frame_id


class Vector3(_Fields):
    """geometry_msgs/Vector3 (and Point)."""

    __slots__ = ("x", "y", "z")

    def __init__(self, x: float, y: float, z: float) -> None:
        self.x, self.y, self.z = x, y, z


class Quaternion(_Fields):
    """geometry_msgs/Quaternion."""

    __slots__ = ("x", "y", "z", "w")

    def __init__(self, x: float, y: float, z: float, w: float) -> None:
        self.x, self.y, self.z, self.w = x, y, z, w


class Pose(_Fields):
    """geometry_msgs/Pose."""

    __slots__ = ("position", "orientation")

    def __init__(self, position: Vector3, orientation: Quaternion) -> None:
        self.position, self.orientation = position, orientation


class Twist(_Fields):
    """geometry_msgs/Twist."""

    __slots__ = ("linear", "angular")

    def __init__(self, linear: Vector3, angular: Vector3) -> None:
        self.linear, self.angular = linear, angular


class PoseWithCovariance(_Fields):
    """geometry_msgs/PoseWithCovariance."""

    __slots__ = ("pose", "covariance")

    def __init__(self, pose: Pose, covariance: tuple[float, ...]) -> None:
        self.pose, self.covariance = pose, covariance


class TwistWithCovariance(_Fields):
    """geometry_msgs/TwistWithCovariance."""

    __slots__ = ("twist", "covariance")

    def __init__(self, twist: Twist, covariance: tuple[float, ...]) -> None:
        self.twist, self.covariance = twist, covariance


class Odometry(_Fields):
    """nav_msgs/Odometry, as read by :func:`read_odometry`."""

    __slots__ = ("header", "child_frame_id", "pose", "twist")

    def __init__(self, header: Header, child_frame_id: str, pose: PoseWithCovariance, twist: TwistWithCovariance) -> None:
        self.header, self.child_frame_id, self.pose, self.twist = header, child_frame_id, pose, twist


class JointState(_Fields):
    """sensor_msgs/JointState, as read by :func:`read_joint_state`."""

    __slots__ = ("header", "name", "position", "velocity", "effort")

    def __init__(self, header: Header, name: list[str], position: list[float], velocity: list[float], effort: list[float]) -> None:
        self.header, self.name, self.position, self.velocity, self.effort = header, name, position, velocity, effort


# -------------------------------------------------------------------- reading
class _Reader:
    """Sequential CDR reader over one sample (alignment from the payload's start)."""

    __slots__ = ("data", "o")

    def __init__(self, data: bytes) -> None:
        _check_header(data)
        self.data = data
        self.o = 4

    def _align(self, n: int) -> None:
        r = (self.o - 4) % n
        if r:
            self.o += n - r

    def unpack(self, fmt: str, size: int, align: int) -> tuple:
        self._align(align)
        try:
            out = struct.unpack_from("<" + fmt, self.data, self.o)
        except struct.error:
            raise DecodeError("sample too short") from None
        self.o += size
        return out

    def string(self) -> str:
        (n,) = self.unpack("I", 4, 4)
        end = self.o + n
        if n == 0 or end > len(self.data):
            raise DecodeError("bad string length")
        raw = self.data[self.o : end - 1]
        self.o = end
        try:
            return raw.decode()
        except UnicodeDecodeError:
            raise DecodeError("string not UTF-8") from None

    def header(self) -> Header:
        sec, nsec = self.unpack("iI", 8, 4)
        return Header(Time(sec, nsec), self.string())

    def doubles(self) -> list[float]:
        (n,) = self.unpack("I", 4, 4)
        if n == 0:
            return []
        if n > (len(self.data) - self.o) // 8:
            raise DecodeError("bad sequence length")
        return list(self.unpack(f"{n}d", 8 * n, 8))


def _check_header(data: bytes) -> None:
    if len(data) < 12 or data[0] != 0 or data[1] != 1:
        raise DecodeError("not a little-endian plain CDR sample" if len(data) >= 4 and data[:2] == b"\0\0" else "not a CDR sample")


def stamp_ns(data: bytes) -> int:
    """The header stamp (ns) of a sample of any message that starts with a std_msgs/Header."""
    _check_header(data)
    sec, nsec = struct.unpack_from("<iI", data, 4)
    return sec * NS_PER_S + nsec


def read_odometry(data: bytes) -> Odometry:
    """nav_msgs/Odometry from its CDR bytes (:class:`DecodeError` if they are not one)."""
    r = _Reader(data)
    h = r.header()
    child = r.string()
    v = r.unpack("85d", 680, 8)
    pose = PoseWithCovariance(Pose(Vector3(v[0], v[1], v[2]), Quaternion(v[3], v[4], v[5], v[6])), v[7:43])
    twist = TwistWithCovariance(Twist(Vector3(v[43], v[44], v[45]), Vector3(v[46], v[47], v[48])), v[49:85])
    return Odometry(h, child, pose, twist)


def read_joint_state(data: bytes) -> JointState:
    """sensor_msgs/JointState from its CDR bytes (:class:`DecodeError` if they are not one)."""
    r = _Reader(data)
    h = r.header()
    (n,) = r.unpack("I", 4, 4)
    if n > len(data):
        raise DecodeError("bad sequence length")
    names = [r.string() for _ in range(n)]
    return JointState(h, names, r.doubles(), r.doubles(), r.doubles())


# -------------------------------------------------------------------- writing
def _string(s: str) -> bytes:
    """A CDR string (to be placed at a multiple of 4)."""
    b = s.encode() + b"\0"
    return struct.pack("<I", len(b)) + b


def _pad(buf: bytearray, align: int) -> None:
    r = (len(buf) - 4) % align
    if r:
        buf += b"\0" * (align - r)


class _Template:
    """A sample's bytes with the stamp at offset 4 and ``count`` doubles at ``self.at``."""

    def __init__(self, prefix: bytearray, count: int, suffix: bytes = b"") -> None:
        _pad(prefix, 8)
        self.at = len(prefix)
        self.buf = prefix + bytes(8 * count) + suffix
        _pad(self.buf, 4)  # as Fast DDS sends a sample: its length a multiple of 4 (rosbags checks it)
        self._stamp = struct.Struct("<iI")
        self._values = struct.Struct(f"<{count}d")

    def pack(self, ns: int, values: Sequence[float]) -> bytes:
        buf = bytearray(self.buf)  # a copy per sample: one writer may serve several threads
        self._stamp.pack_into(buf, 4, ns // NS_PER_S, ns % NS_PER_S)
        self._values.pack_into(buf, self.at, *values)
        return bytes(buf)


def _header_prefix(frame_id: str) -> bytearray:
    return bytearray(_LE_HEADER + bytes(8) + _string(frame_id))


class Vector3StampedWriter:
    """geometry_msgs/Vector3Stamped with a fixed ``frame_id``."""

    def __init__(self, frame_id: str) -> None:
        self._t = _Template(_header_prefix(frame_id), 3)

    def pack(self, ns: int, v: Sequence[float]) -> bytes:
        """The sample stamped ``ns`` with vector ``v``."""
        return self._t.pack(ns, (float(v[0]), float(v[1]), float(v[2])))


class QuaternionStampedWriter:
    """geometry_msgs/QuaternionStamped with a fixed ``frame_id``."""

    def __init__(self, frame_id: str) -> None:
        self._t = _Template(_header_prefix(frame_id), 4)

    def pack(self, ns: int, q: Sequence[float]) -> bytes:
        """The sample stamped ``ns`` with quaternion ``q`` = (x, y, z, w)."""
        return self._t.pack(ns, (float(q[0]), float(q[1]), float(q[2]), float(q[3])))


class OdometryWriter:
    """nav_msgs/Odometry with fixed frames and zero covariances: pose and twist change per sample."""

    def __init__(self, frame_id: str, child_frame_id: str) -> None:
        prefix = _header_prefix(frame_id)
        _pad(prefix, 4)
        prefix += _string(child_frame_id)
        self._t = _Template(prefix, 85)
        self._values = [0.0] * 85

    def pack(self, ns: int, p: Sequence[float], q: Sequence[float], v_body: Sequence[float], w_body: Sequence[float]) -> bytes:
        """The sample stamped ``ns``: position and orientation (x, y, z, w) in the frame, twist in the child frame."""
        vals = self._values
        vals[0:3] = p
        vals[3:7] = q
        vals[43:46] = v_body
        vals[46:49] = w_body
        return self._t.pack(ns, vals)


class JointStateWriter:
    """sensor_msgs/JointState with fixed names and only ``velocity`` set (the rotor command)."""

    def __init__(self, frame_id: str, names: Sequence[str]) -> None:
        prefix = _header_prefix(frame_id)
        _pad(prefix, 4)
        prefix += struct.pack("<I", len(names))
        for n in names:
            _pad(prefix, 4)
            prefix += _string(n)
        _pad(prefix, 4)
        prefix += struct.pack("<I", 0)  # position: empty
        _pad(prefix, 4)
        prefix += struct.pack("<I", len(names))  # velocity: one per joint
        self._n = len(names)
        self._t = _Template(prefix, self._n, struct.pack("<I", 0))  # effort: empty

    def pack(self, ns: int, velocity: Sequence[float]) -> bytes:
        """The sample stamped ``ns`` with one velocity per name."""
        if len(velocity) != self._n:
            raise ValueError(f"{len(velocity)} velocities for {self._n} joints")
        return self._t.pack(ns, [float(x) for x in velocity])
