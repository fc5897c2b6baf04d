"""Publisher admission: a node takes an input only from the publishers of the nodes it expects.

Any participant of the ROS domain can publish on a topic. A :class:`Gate` per node holds,
for each guarded topic, the nodes (fully qualified names) whose publishers it admits; each
matched publisher is resolved from the graph (``get_publishers_info_by_topic``: node name,
namespace and GID) and every sample is checked by its publisher's GID before anything else
is done with it: a set lookup on 16 bytes. A foreign publisher's samples are refused
unread, counted per publisher, named in ``/diagnostics`` and warned about once.

rclpy (Jazzy) hands a subscription callback a ``MessageInfo`` without the publisher's GID
(only its timestamps and sequence numbers), and the EventsExecutor cannot call a callback
that takes one. So :class:`GuardedSubscription` takes each sample itself: a ``Waitable``
around an rcl subscription (both executors run it), taken with
``rcl_take_serialized_message`` through ``ctypes``, which fills ``rmw_message_info_t``
with the writer's GID. An admitted sample is passed on as its CDR bytes (``raw``) or
deserialized; a refused one is never copied out of the reader.
"""

from __future__ import annotations

import ctypes
import os
import sys
import time
from collections.abc import Callable, Iterable
from typing import Any

from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.qos import QoSProfile
from rclpy.serialization import deserialize_message
from rclpy.type_support import check_is_valid_msg_type
from rclpy.waitable import NumberOfEntities, Waitable

#: how often (wall time) a publisher not yet in the graph's cache is looked up again while its samples come
RESOLVE_PERIOD_S = 0.01
#: node names the rmw reports before a participant's node information has arrived
UNKNOWN = "_NODE_NAME_UNKNOWN_"


# ------------------------------------------------------------------ rcl through ctypes
class _Allocator(ctypes.Structure):
    _fields_ = [(n, ctypes.c_void_p) for n in ("allocate", "deallocate", "reallocate", "zero_allocate", "state")]


class _Bytes(ctypes.Structure):  # rcutils_uint8_array_t (rcl_serialized_message_t)
    _fields_ = [("buffer", ctypes.c_void_p), ("buffer_length", ctypes.c_size_t), ("buffer_capacity", ctypes.c_size_t), ("allocator", _Allocator)]


class _MessageInfo(ctypes.Structure):  # rmw_message_info_t (Jazzy: RMW_GID_STORAGE_SIZE 16), with room to spare
    _fields_ = [
        ("source_timestamp", ctypes.c_int64),
        ("received_timestamp", ctypes.c_int64),
        ("publication_sequence_number", ctypes.c_uint64),
        ("reception_sequence_number", ctypes.c_uint64),
        ("gid_implementation", ctypes.c_void_p),
        ("gid", ctypes.c_uint8 * 16),
        ("from_intra_process", ctypes.c_bool),
        ("_spare", ctypes.c_uint8 * 64),
    ]


_LIBS: dict[str, Any] = {}


def _rcl() -> tuple[Any, Any]:
    """The librcl and librcutils rclpy loaded (beside the interpreter's ``lib/`` in a venv, else found by name)."""
    if not _LIBS:
        here = os.path.join(sys.prefix, "lib")
        names = {"rcl": "librcl.so", "rcutils": "librcutils.so"}
        for key, name in names.items():
            path = os.path.join(here, name)
            _LIBS[key] = ctypes.CDLL(path if os.path.exists(path) else name)
        rcl, rcu = _LIBS["rcl"], _LIBS["rcutils"]
        rcl.rcl_take_serialized_message.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
        rcl.rcl_take_serialized_message.restype = ctypes.c_int
        rcu.rcutils_get_default_allocator.restype = _Allocator
        rcu.rcutils_uint8_array_init.argtypes = [ctypes.POINTER(_Bytes), ctypes.c_size_t, ctypes.POINTER(_Allocator)]
        rcu.rcutils_uint8_array_fini.argtypes = [ctypes.POINTER(_Bytes)]
    return _LIBS["rcl"], _LIBS["rcutils"]


async def _nothing() -> None:
    return None


# ------------------------------------------------------------------ the gate
class Gate:
    """Which publishers a node admits on its guarded topics, and what it refused (see module docstring).

    Parameters
    ----------
    node : rclpy.node.Node
        The node (its namespace resolves relative node names, its logger warns).
    extra : iterable of str
        Nodes admitted on every guarded topic besides the expected ones (a user's teleop
        node); a name without a leading ``/`` is in the node's namespace.
    """

    def __init__(self, node, extra: Iterable[str] = ()) -> None:  # noqa: ANN001
        self.node = node
        self.extra = {self.qualify(n) for n in extra if n}
        self.expected: dict[str, set[str]] = {}  # guarded topic (as the node names it) -> admitted nodes
        self.admitted: dict[str, set[bytes]] = {}  # topic -> GIDs of admitted publishers
        self.foreign: dict[str, dict[bytes, str]] = {}  # topic -> GID -> refused publisher's node
        #: messages refused per topic (its full name) and publisher node (``unresolved`` while the graph does not know it yet)
        self.refused: dict[str, dict[str, int]] = {}
        self._resolved_name: dict[str, str] = {}
        self._looked_up: dict[str, float] = {}
        self._warned: set[tuple[str, str]] = set()

    def qualify(self, name: str) -> str:
        """A node name made fully qualified in the node's namespace."""
        if name.startswith("/"):
            return name
        ns = self.node.get_namespace().rstrip("/")
        return f"{ns}/{name}"

    def guard(self, topic: str, nodes: Iterable[str]) -> None:
        """Admit ``topic`` from ``nodes`` (names in the node's namespace, or fully qualified) and :attr:`extra`."""
        self.expected[topic] = {self.qualify(n) for n in nodes} | self.extra
        self._resolved_name[topic] = self.node.resolve_topic_name(topic)
        self.admitted.setdefault(topic, set())
        self.foreign.setdefault(topic, {})

    def refresh(self) -> None:
        """Look every guarded topic's publishers up in the graph (a steady timer calls it, so an intruder is named before it sends)."""
        for topic in self.expected:
            self._lookup(topic)

    def refresh_topic(self, topic: str) -> None:
        """Look ``topic``'s publishers up in the graph now."""
        self._lookup(topic)

    def _lookup(self, topic: str) -> None:
        name = self._resolved_name[topic]
        self._looked_up[topic] = time.monotonic()
        admitted, foreign, expected = self.admitted[topic], self.foreign[topic], self.expected[topic]
        for info in self.node.get_publishers_info_by_topic(name):
            if info.node_name == UNKNOWN:
                continue
            gid = bytes(info.endpoint_gid)[:16]
            if gid in admitted or gid in foreign:
                continue
            who = f"{info.node_namespace.rstrip('/')}/{info.node_name}"
            if who in expected:
                admitted.add(gid)
            else:
                foreign[gid] = who
                self._warn(topic, who)

    def _warn(self, topic: str, who: str) -> None:
        if (topic, who) in self._warned:
            return
        self._warned.add((topic, who))
        allowed = ", ".join(sorted(self.expected[topic])) or "none"
        self.node.get_logger().warning(
            f"publisher {who} on {self._resolved_name[topic]} is not one this node admits ({allowed}): its messages are refused and counted"
            " (parameter extra_publishers admits more)"
        )

    def admits(self, topic: str, gid: bytes) -> bool:
        """True for a sample from an admitted publisher; a refused one is counted by publisher."""
        if gid in self.admitted[topic]:
            return True
        who = self.foreign[topic].get(gid)
        if who is None:
            if time.monotonic() - self._looked_up.get(topic, -1.0) >= RESOLVE_PERIOD_S:
                self._lookup(topic)
                if gid in self.admitted[topic]:
                    return True
                who = self.foreign[topic].get(gid)
            who = who or "unresolved"
        per = self.refused.setdefault(self._resolved_name[topic], {})
        per[who] = per.get(who, 0) + 1
        return False

    def diagnostic_values(self) -> dict[str, int]:
        """``refused <topic> from <node>``: count, for ``/diagnostics``."""
        return {f"refused {t} from {who}": n for t, per in sorted(self.refused.items()) for who, n in sorted(per.items())}


class GuardedSubscription(Waitable):
    """A subscription whose samples pass ``gate`` by publisher GID before ``callback`` sees them (see module docstring).

    Parameters
    ----------
    node : rclpy.node.Node
        Node it belongs to (it is added as a waitable of the node's default callback group).
    msg_type : type
        Message class of the topic.
    topic : str
        Topic name (relative names resolve in the node's namespace).
    qos : QoSProfile
        The reader's QoS.
    callback : callable
        Called with the CDR bytes (``raw``) or the deserialized message of an admitted sample.
    gate : Gate
        Decides which publishers are admitted (``topic`` must be guarded in it).
    raw : bool
        Hand ``callback`` the bytes instead of a message.
    """

    def __init__(self, node, msg_type: type, topic: str, qos: QoSProfile, callback: Callable[[Any], None], gate: Gate, raw: bool = False) -> None:  # noqa: ANN001
        super().__init__(node.default_callback_group)
        self._rcl, rcu = _rcl()
        check_is_valid_msg_type(msg_type)  # (loads its type support)
        with node.handle:
            self.handle = _rclpy.Subscription(node.handle, msg_type, topic, qos.get_c_qos_profile())
        self.topic, self.msg_type, self.raw, self.callback, self.gate = topic, msg_type, raw, callback, gate
        self._buffer, self._info = _Bytes(), _MessageInfo()
        allocator = rcu.rcutils_get_default_allocator()
        if rcu.rcutils_uint8_array_init(ctypes.byref(self._buffer), 512, ctypes.byref(allocator)) != 0:
            raise MemoryError("could not allocate a serialized message buffer")
        self._args = (self.handle.pointer, ctypes.addressof(self._buffer), ctypes.addressof(self._info), None)
        self._gid_at = ctypes.addressof(self._info) + _MessageInfo.gid.offset
        self._index = 0
        node.add_waitable(self)

    def get_publisher_count(self) -> int:
        """Admitted publishers matched (as ``Subscription.get_publisher_count``, an intruder not counted)."""
        self.gate.refresh_topic(self.topic)
        return min(self.handle.get_publisher_count(), len(self.gate.admitted[self.topic]))

    def __enter__(self) -> None:
        self.handle.__enter__()

    def __exit__(self, *exc: object) -> None:
        self.handle.__exit__(*exc)

    def get_num_entities(self) -> NumberOfEntities:
        """One subscription."""
        return NumberOfEntities(1, 0, 0, 0, 0, 0)

    def add_to_wait_set(self, wait_set) -> None:  # noqa: ANN001
        """Add the rcl subscription."""
        self._index = wait_set.add_subscription(self.handle)

    def is_ready(self, wait_set) -> bool:  # noqa: ANN001
        """True when the subscription has a sample."""
        return wait_set.is_ready("subscription", self._index)

    def take_data(self) -> bytes | None:
        """One sample's bytes if its publisher is admitted, else None (refused unread, or nothing there)."""
        if self._rcl.rcl_take_serialized_message(*self._args) != 0:
            return None
        if not self.gate.admits(self.topic, ctypes.string_at(self._gid_at, 16)):
            return None
        return ctypes.string_at(self._buffer.buffer, self._buffer.buffer_length)

    def execute(self, data: bytes | None):  # noqa: ANN201
        """Run the callback now, at once (the EventsExecutor would otherwise queue it as a task); returns an awaitable that is done."""
        if data is not None:
            self.callback(data if self.raw else deserialize_message(data, self.msg_type))
        return _nothing()

    def destroy(self) -> None:
        """Free the sample buffer and the rcl subscription (before the node's own)."""
        if self._buffer.buffer:
            _rcl()[1].rcutils_uint8_array_fini(ctypes.byref(self._buffer))
        self.handle.destroy_when_not_in_use()
