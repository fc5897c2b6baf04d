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

The readers return plain values, no message objects: what the nodes check and keep
(:func:`hexrotor_control.graph.series.odometry_values`, a command's speeds).
"""

from __future__ import annotations

import struct
from collections.abc import Sequence

NS_PER_S = 1_000_000_000
_LE_HEADER = b"\x00\x01\x00\x00"


class DecodeError(ValueError):
    """Bytes that are not a sample of the expected message type."""


# -------------------------------------------------------------------- reading
_U32 = struct.Struct("<I")
_STAMP = struct.Struct("<iI")
_STRINGS: dict[bytes, str] = {}  # decoded strings by their bytes (bounded)
_POSE = struct.Struct("<7d")
_TWIST = struct.Struct("<6d")
_DOUBLES: dict[int, struct.Struct] = {}


def _check_header(data: bytes) -> None:
    if len(data) < 12 or data[0] != 0 or data[1] != 1:
        raise DecodeError("not a little-endian plain CDR sample" if len(data) >= 4 and data[:2] == b"\0\0" else "not a CDR sample")


def stamp_ns(data: bytes) -> int:
    """The header stamp (ns) of a sample of any message that starts with a std_msgs/Header."""
    _check_header(data)
    sec, nsec = _STAMP.unpack_from(data, 4)
    return sec * NS_PER_S + nsec


def _text(data: bytes, at: int) -> tuple[str, int]:
    """The CDR string at payload offset ``at`` (a multiple of 4) and the offset after it."""
    try:
        (n,) = _U32.unpack_from(data, at)
    except struct.error:
        raise DecodeError("sample too short") from None
    start, end = at + 4, at + 4 + n
    if n == 0 or end > len(data):
        raise DecodeError("bad string length")
    raw = data[start : end - 1]
    text = _STRINGS.get(raw)  # frame ids and joint names repeat in every sample
    if text is None:
        try:
            text = raw.decode()
        except UnicodeDecodeError:
            raise DecodeError("string not UTF-8") from None
        if len(_STRINGS) < 1024:
            _STRINGS[raw] = text
    return text, end


def _aligned(o: int, n: int) -> int:
    return o + (-(o - 4) % n)


def _odometry_layout(data: bytes) -> tuple[int, str, str, int]:
    """Stamp (ns), frames and the offset of the pose in an Odometry sample."""
    _check_header(data)
    sec, nsec = _STAMP.unpack_from(data, 4)
    frame, o = _text(data, 12)
    child, o = _text(data, _aligned(o, 4))
    o = _aligned(o, 8)
    if len(data) < o + 680:
        raise DecodeError("sample too short")
    return sec * NS_PER_S + nsec, frame, child, o


#: Odometry layouts seen, by their frame ids' bytes (the sample from offset 12 to the pose): the frames and the pose's offset (bounded)
_ODOMETRY_LAYOUTS: dict[bytes, tuple[str, str, int]] = {}


def read_odometry_values(data: bytes) -> tuple[int, str, str, tuple[float, ...]]:
    """Stamp (ns), ``frame_id``, ``child_frame_id`` and the 13 values of :func:`hexrotor_control.graph.series.odometry_values`.

    What the nodes take from every odometry sample (about 2 us; 1 us for frames seen before,
    whose bytes give the pose's offset without reading the strings again).
    """
    _check_header(data)
    for head, (frame, child, o) in _ODOMETRY_LAYOUTS.items():
        if data.startswith(head, 12) and len(data) >= o + 680:
            sec, nsec = _STAMP.unpack_from(data, 4)
            return sec * NS_PER_S + nsec, frame, child, _POSE.unpack_from(data, o) + _TWIST.unpack_from(data, o + 344)
    ns, frame, child, o = _odometry_layout(data)
    if len(_ODOMETRY_LAYOUTS) < 4:
        _ODOMETRY_LAYOUTS[bytes(data[12:o])] = (frame, child, o)
    return ns, frame, child, _POSE.unpack_from(data, o) + _TWIST.unpack_from(data, o + 344)


def _doubles(data: bytes, at: int) -> tuple[list[float], int]:
    """The CDR sequence of doubles at payload offset ``at`` (a multiple of 4) and the offset after it."""
    try:
        (n,) = _U32.unpack_from(data, at)
    except struct.error:
        raise DecodeError("sample too short") from None
    if n == 0:
        return [], at + 4
    o = _aligned(at + 4, 8)
    if n > (len(data) - o) // 8:
        raise DecodeError("bad sequence length")
    st = _DOUBLES.get(n) or struct.Struct(f"<{n}d")
    if n <= 64:
        _DOUBLES[n] = st  # the lengths that repeat (a rotor command's six); bounded
    return list(st.unpack_from(data, o)), o + 8 * n


#: JointState layouts seen, by sample length: (the bytes from the frame id to the velocities, their offset and
#: count, the bytes after them). A sample whose bytes around its velocities are those of one seen before has
#: the same layout: the velocities are read at once instead of walking the names (bounded).
_JOINT_LAYOUTS: dict[int, tuple[bytes, int, struct.Struct, bytes]] = {}


def read_joint_velocity(data: bytes) -> tuple[int, list[float]]:
    """Stamp (ns) and ``velocity`` of a sensor_msgs/JointState sample, the names skipped unread (what the sim takes)."""
    _check_header(data)
    sec, nsec = _STAMP.unpack_from(data, 4)
    known = _JOINT_LAYOUTS.get(len(data))
    if known is not None:
        head, at, st, tail = known
        if data.startswith(head, 12) and data.endswith(tail):
            return sec * NS_PER_S + nsec, list(st.unpack_from(data, at))
    velocity, at = _joint_velocity(data)
    if len(_JOINT_LAYOUTS) < 16 and 0 < len(velocity) <= 64:
        end = at + 8 * len(velocity)
        _JOINT_LAYOUTS[len(data)] = (bytes(data[12:at]), at, _DOUBLES[len(velocity)], bytes(data[end:]))
    return sec * NS_PER_S + nsec, velocity


def _joint_velocity(data: bytes) -> tuple[list[float], int]:
    """A JointState sample's ``velocity`` and its payload offset, read field by field (names and positions skipped)."""
    _, o = _text(data, 12)
    o = _aligned(o, 4)
    try:
        (n,) = _U32.unpack_from(data, o)
        o += 4
        for _ in range(min(n, len(data))):
            o = _aligned(o, 4)
            (k,) = _U32.unpack_from(data, o)
            o += 4 + k
    except struct.error:
        raise DecodeError("sample too short") from None
    if n > len(data) or o > len(data):
        raise DecodeError("bad sequence length")
    _, o = _doubles(data, _aligned(o, 4))  # position
    velocity, end = _doubles(data, _aligned(o, 4))
    return velocity, end - 8 * len(velocity)


_STAMPED = {n: struct.Struct(f"<{n}d") for n in (3, 4)}


def read_stamped_doubles(data: bytes, count: int) -> tuple[int, tuple[float, ...]]:
    """Stamp (ns) and the ``count`` doubles after the header of a stamped sample (the ``frame_id`` skipped unread).

    geometry_msgs/Vector3Stamped (3: x, y, z) and QuaternionStamped (4: x, y, z, w): the
    telemetry and setpoints a run's series is built from (the monitor, bags).
    """
    _check_header(data)
    sec, nsec = _STAMP.unpack_from(data, 4)
    try:
        (n,) = _U32.unpack_from(data, 12)
    except struct.error:
        raise DecodeError("sample too short") from None
    o = _aligned(16 + n, 8)
    st = _STAMPED.get(count) or struct.Struct(f"<{count}d")
    if len(data) < o + 8 * count:
        raise DecodeError("sample too short")
    return sec * NS_PER_S + nsec, st.unpack_from(data, o)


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


_ZERO_COVARIANCE = (0.0,) * 36


class OdometryWriter:
    """nav_msgs/Odometry with fixed frames and zero covariances: pose and twist change per sample."""

    def __init__(self, frame_id: str, child_frame_id: str) -> None:
        prefix = _header_prefix(frame_id)
        _pad(prefix, 4)
        prefix += _string(child_frame_id)
        self._t = _Template(prefix, 85)

    def pack(self, ns: int, p: Sequence[float], q: Sequence[float], v_body: Sequence[float], w_body: Sequence[float]) -> bytes:
        """The sample stamped ``ns``: position and orientation (x, y, z, w) in the frame, twist in the child frame."""
        if (len(p), len(q), len(v_body), len(w_body)) != (3, 4, 3, 3):
            raise ValueError(f"odometry needs 3 + 4 + 3 + 3 values, got {len(p)} + {len(q)} + {len(v_body)} + {len(w_body)}")
        # a tuple per sample: a shared list would be one writer's state across threads, and a
        # wrong-length slice assignment would have changed its length for every later sample
        return self._t.pack(ns, (*p, *q, *_ZERO_COVARIANCE, *v_body, *w_body, *_ZERO_COVARIANCE))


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


class TFMessageWriter:
    """tf2_msgs/TFMessage with one transform between fixed frames: the ``/tf`` made from odometry (recorder, foxglove_node)."""

    def __init__(self, frame_id: str, child_frame_id: str) -> None:
        prefix = bytearray(_LE_HEADER + struct.pack("<I", 1) + bytes(8) + _string(frame_id))  # one transform; its header's stamp at 8
        _pad(prefix, 4)
        prefix += _string(child_frame_id)
        _pad(prefix, 8)
        self.at = len(prefix)
        self.buf = prefix + bytes(8 * 7)
        _pad(self.buf, 4)

    def pack(self, ns: int, translation: Sequence[float], rotation: Sequence[float]) -> bytes:
        """The sample: the transform stamped ``ns``, translation (x, y, z) and rotation (x, y, z, w)."""
        buf = bytearray(self.buf)
        _STAMP.pack_into(buf, 8, ns // NS_PER_S, ns % NS_PER_S)
        _POSE.pack_into(buf, self.at, *translation, *rotation)
        return bytes(buf)
