"""rosbag2-compatible MCAP bags without rosbag2: schemas, writer, metadata.yaml (reading and recovery: :mod:`hexrotor_control.graph.bag_read`).

Layout of a bag directory (what ``ros2 bag info`` and Foxglove expect)::

    <name>/metadata.yaml      rosbag2 metadata, version 9 (Jazzy)
    <name>/<name>_0.mcap      MCAP, profile "ros2", cdr messages, ros2msg schemas

* Schemas are built as rosbag2 builds them: the root ``.msg`` text, then every dependency
  once, each after a line of 80 ``=`` and ``MSG: pkg/Type`` (depth-first, in field order).
* Channels carry ``offered_qos_profiles`` (YAML list, the v9 form) and ``topic_type_hash``
  (``RIHS01_...``, as the publisher advertised it) in their metadata.
* Messages are the publishers' raw CDR bytes; log time = receive time.
* Chunks are zstd-compressed with message indexes, and the summary has statistics.
* What made the bag (:mod:`hexrotor_control.graph.provenance`) is in MCAP metadata records and
  attachments, written outside the chunks as soon as they are known (so on disk from the
  start); the ``hexrotor`` metadata record is the summary that ``metadata.yaml``'s
  ``custom_data`` repeats.
* The file is written unbuffered and every chunk goes to the OS as soon as it is full, so
  after a SIGKILL every chunk written before the kill is on disk; :func:`~hexrotor_control.graph.bag_read.recover` rebuilds a
  complete bag (summary, index, metadata.yaml) from them.

Nothing here imports ROS.
"""

from __future__ import annotations

import os
import re
import shutil
import sys
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import yaml
from mcap.writer import CompressionType, IndexType, Writer

SEPARATOR = "=" * 80
_PRIMITIVES = {
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16",
    "int32", "uint32", "int64", "uint64", "string", "wstring", "time", "duration",
}  # fmt: skip

#: Definitions the recorder may need whose Python packages are not installed (no wheel).
BUILTIN_DEFINITIONS = {
    "tf2_msgs/TFMessage": "geometry_msgs/TransformStamped[] transforms\n",
}


#: Name of the metadata record that holds the bag's ``custom_data`` summary.
SUMMARY_RECORD = "hexrotor"


class BagError(RuntimeError):
    """The bag cannot be written or read; the message says why."""


# ------------------------------------------------------------------ schemas
def msg_search_path() -> list[Path]:
    """Share folders that may hold ``<pkg>/msg/<Type>.msg``: the ament prefixes, then this Python's prefix."""
    prefixes = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    prefixes += [sys.prefix]
    return [Path(p) / "share" for p in prefixes]


def _read_definition(pkg: str, name: str) -> str:
    key = f"{pkg}/{name}"
    for share in msg_search_path():
        f = share / pkg / "msg" / f"{name}.msg"
        if f.is_file():
            return f.read_text(encoding="utf-8")
    if key in BUILTIN_DEFINITIONS:
        return BUILTIN_DEFINITIONS[key]
    raise BagError(f"no message definition for {key} (looked in {', '.join(str(s) for s in msg_search_path())})")


def _dependencies(pkg: str, text: str) -> list[str]:
    """Types used by the fields of one definition, as ``pkg/Type``, in field order."""
    out = []
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip()
        parts = line.split(maxsplit=2)
        if len(parts) < 2:
            continue
        kind, name = parts[0], parts[1]
        if "=" in name or (len(parts) == 3 and parts[2].startswith("=")):
            continue  # a constant: TYPE NAME=VALUE
        base = re.sub(r"<=\d+$", "", re.sub(r"\[[^\]]*\]$", "", kind))
        if base in _PRIMITIVES:
            continue
        if "/" in base:
            out.append(base.replace("/msg/", "/"))
        else:
            out.append("std_msgs/Header" if base == "Header" else f"{pkg}/{base}")
    return out


def schema_text(msgtype: str) -> str:
    """rosbag2-style ``ros2msg`` schema of ``pkg/msg/Type`` (or ``pkg/Type``)."""
    pkg, _, name = msgtype.replace("/msg/", "/").partition("/")
    root = _read_definition(pkg, name)
    parts = [root.rstrip("\n")]
    seen = {f"{pkg}/{name}"}

    def visit(p: str, text: str) -> None:
        for dep in _dependencies(p, text):
            if dep in seen:
                continue
            seen.add(dep)
            dp, _, dn = dep.partition("/")
            dtext = _read_definition(dp, dn)
            parts.append(f"{SEPARATOR}\nMSG: {dep}\n{dtext.rstrip(chr(10))}")
            visit(dp, dtext)

    visit(pkg, root)
    return "\n".join(parts) + "\n"


# --------------------------------------------------------------------- QoS
def qos_dict(history: str, depth: int, reliability: str, durability: str, liveliness: str = "automatic", **durations: int) -> dict:
    """One offered QoS profile in rosbag2's v9 metadata form (durations in ns; 0 = default)."""

    def d(ns: int) -> dict:
        return {"sec": int(ns // 1_000_000_000), "nsec": int(ns % 1_000_000_000)}

    return {
        "history": history,
        "depth": int(depth),
        "reliability": reliability,
        "durability": durability,
        "deadline": d(durations.get("deadline", 0)),
        "lifespan": d(durations.get("lifespan", 0)),
        "liveliness": liveliness,
        "liveliness_lease_duration": d(durations.get("liveliness_lease_duration", 0)),
        "avoid_ros_namespace_conventions": False,
    }


# ------------------------------------------------------------------ writer
@dataclass
class Topic:
    """One recorded topic."""

    name: str
    type: str  # pkg/msg/Type
    qos: list[dict]
    type_hash: str = ""
    channel_id: int = 0
    count: int = 0


class _Unbuffered:
    """File wrapper whose writes go straight to the OS (survive a SIGKILL of this process)."""

    def __init__(self, path: Path) -> None:
        self._f = open(path, "wb", buffering=0)  # noqa: SIM115 - closed in close()

    def write(self, b: bytes) -> int:
        view = memoryview(b)
        while view:
            n = self._f.write(view)
            view = view[n:]
        return len(b)

    def tell(self) -> int:
        return self._f.tell()

    def flush(self) -> None:
        pass

    def close(self) -> None:
        self._f.close()


def check_output(directory: Path, min_free_bytes: int) -> None:
    """Refuse a missing-and-uncreatable, unwritable or (nearly) full output directory."""
    if directory.exists() and not directory.is_dir():
        raise BagError(f"output path {directory} is not a directory")
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise BagError(f"cannot create output directory {directory}: {exc.strerror}") from None
    if not directory.is_dir():
        raise BagError(f"output path {directory} is not a directory")
    try:
        with tempfile.NamedTemporaryFile(dir=directory, prefix=".write-test-"):
            pass
    except OSError as exc:
        raise BagError(f"output directory {directory} is not writable: {exc.strerror}") from None
    free = shutil.disk_usage(directory).free
    if free < min_free_bytes:
        raise BagError(f"not enough free space in {directory}: {free} bytes free, {min_free_bytes} required")


class BagWriter:
    """Write one rosbag2 bag directory (see module docstring).

    Parameters
    ----------
    directory : path
        Parent folder; the bag is ``directory / name``.
    name : str
        Bag name (folder and file stem).
    chunk_size : int
        Bytes of messages per chunk; a smaller chunk loses less on a SIGKILL.
    min_free_bytes : int
        Refuse to start with less free space than this.
    """

    def __init__(self, directory: str | Path, name: str, chunk_size: int = 256 * 1024, min_free_bytes: int = 50 * 2**20, compression: str = "zstd") -> None:
        parent = Path(directory)
        check_output(parent, min_free_bytes)
        self.path = parent / name
        if self.path.exists():
            raise BagError(f"bag {self.path} already exists")
        self.path.mkdir()
        self.mcap_path = self.path / f"{name}_0.mcap"
        self._file = _Unbuffered(self.mcap_path)
        comp = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}[compression]
        self.compression = compression
        self._w = Writer(self._file, chunk_size=chunk_size, compression=comp, index_types=IndexType.ALL)
        self._w.start(profile="ros2", library="hexrotor recorder (mcap python)")
        self._schemas: dict[str, int] = {}
        self.topics: dict[str, Topic] = {}
        self.start_ns: int | None = None
        self.end_ns: int | None = None
        self.custom_data: dict[str, str] = {}
        self.metadata_records: list[tuple[str, dict[str, str]]] = []
        self.attachments: list[tuple[str, str, bytes]] = []
        self._summary_written = False
        self.closed = False

    def add_metadata(self, name: str, data: dict[str, str]) -> None:
        """Write an MCAP metadata record now (outside the chunks: on disk at once)."""
        data = {str(k): str(v) for k, v in data.items()}
        self._w.add_metadata(name, data)
        self.metadata_records.append((name, data))

    def add_attachment(self, name: str, data: bytes, media_type: str = "text/plain", log_time_ns: int = 0) -> None:
        """Write an MCAP attachment now (outside the chunks: on disk at once)."""
        self._w.add_attachment(create_time=log_time_ns, log_time=log_time_ns, name=name, media_type=media_type, data=data)
        self.attachments.append((name, media_type, data))

    def write_summary(self) -> None:
        """Write ``custom_data`` as the ``hexrotor`` metadata record now (once; :meth:`close` does it otherwise)."""
        if not self._summary_written:
            self._summary_written = True
            self.add_metadata(SUMMARY_RECORD, self.custom_data)

    def add_topic(self, name: str, msgtype: str, qos: list[dict], type_hash: str = "", definition: str | None = None) -> Topic:
        """Register a topic (its schema once per type); returns the topic record."""
        if name in self.topics:
            return self.topics[name]
        if msgtype not in self._schemas:
            text = definition if definition is not None else schema_text(msgtype)
            self._schemas[msgtype] = self._w.register_schema(name=msgtype, encoding="ros2msg", data=text.encode())
        meta = {"offered_qos_profiles": yaml.safe_dump(qos, default_flow_style=False, sort_keys=False).strip(), "topic_type_hash": type_hash}
        cid = self._w.register_channel(topic=name, message_encoding="cdr", schema_id=self._schemas[msgtype], metadata=meta)
        self.topics[name] = Topic(name, msgtype, qos, type_hash, cid)
        return self.topics[name]

    def write(self, topic: Topic, data: bytes, log_time_ns: int) -> None:
        """Append one serialized message."""
        self._w.add_message(channel_id=topic.channel_id, log_time=log_time_ns, data=data, publish_time=log_time_ns, sequence=topic.count)
        topic.count += 1
        self.start_ns = log_time_ns if self.start_ns is None else min(self.start_ns, log_time_ns)
        self.end_ns = log_time_ns if self.end_ns is None else max(self.end_ns, log_time_ns)

    def close(self) -> Path:
        """Finish the MCAP (summary, indexes, statistics) and write metadata.yaml."""
        if self.closed:
            return self.path
        self.closed = True
        meta = metadata(self.path.name, self.mcap_path.name, list(self.topics.values()), self.start_ns, self.end_ns, self.compression, self.custom_data)
        if self.custom_data and not self._summary_written:
            self.write_summary()
        self._w.add_metadata("rosbag2", {"serialized_metadata": yaml.safe_dump(meta["rosbag2_bagfile_information"], sort_keys=False), "ROS_DISTRO": "jazzy"})
        self._w.finish()
        self._file.close()
        write_metadata(self.path, meta)
        return self.path


def metadata(
    name: str, file_name: str, topics: Iterable[Topic], start_ns: int | None, end_ns: int | None, compression: str = "zstd", custom: dict | None = None
) -> dict:
    """rosbag2 ``metadata.yaml`` content, version 9."""
    topics = list(topics)
    start = start_ns or 0
    duration = max(0, (end_ns or start) - start)
    count = sum(t.count for t in topics)
    return {
        "rosbag2_bagfile_information": {
            "version": 9,
            "storage_identifier": "mcap",
            "duration": {"nanoseconds": duration},
            "starting_time": {"nanoseconds_since_epoch": start},
            "message_count": count,
            "topics_with_message_count": [
                {
                    "topic_metadata": {
                        "name": t.name,
                        "type": t.type,
                        "serialization_format": "cdr",
                        "offered_qos_profiles": t.qos,
                        "type_description_hash": t.type_hash,
                    },
                    "message_count": t.count,
                }
                for t in topics
            ],
            "compression_format": "",
            "compression_mode": "",
            "relative_file_paths": [file_name],
            "files": [{"path": file_name, "starting_time": {"nanoseconds_since_epoch": start}, "duration": {"nanoseconds": duration}, "message_count": count}],
            "custom_data": {"recorder": "hexrotor recorder_node", "chunk_compression": compression, **(custom or {})},
            "ros_distro": "jazzy",
        }
    }


def write_metadata(bag: Path, meta: dict) -> None:
    """Write metadata.yaml atomically."""
    tmp = bag / "metadata.yaml.tmp"
    tmp.write_text(yaml.safe_dump(meta, default_flow_style=False, sort_keys=False), encoding="utf-8")
    tmp.replace(bag / "metadata.yaml")
