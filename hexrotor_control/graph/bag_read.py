"""Reading rosbag2 MCAP bags without rosbag2: records of a possibly truncated file, metadata.yaml, recovery.

The writer, schemas and ``metadata.yaml`` content are in :mod:`hexrotor_control.graph.bag`.

Nothing here imports ROS.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, field
from pathlib import Path

import yaml
from mcap.records import Attachment, Channel, Chunk, Message, Metadata, Schema
from mcap.stream_reader import StreamReader

from hexrotor_control.graph.bag import SUMMARY_RECORD, BagError, BagWriter, Topic

#: libyaml's safe loader where PyYAML has it (the same data as ``yaml.safe_load``, ten times faster on a bag's metadata.yaml)
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


# ----------------------------------------------------------------- recovery
@dataclass
class Readable:
    """What can be read from the start of a possibly truncated MCAP file."""

    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    messages: list[Message] = field(default_factory=list)
    metadata: list[Metadata] = field(default_factory=list)
    attachments: list[Attachment] = field(default_factory=list)


def readable_records(mcap_file: Path, messages: bool = True) -> Readable:
    """Every record that can be read from the start of a possibly truncated MCAP file (messages too unless ``messages=False``)."""
    out = Readable()
    with open(mcap_file, "rb") as f:
        reader = StreamReader(f, skip_magic=False, emit_chunks=not messages)
        try:
            for rec in reader.records:
                if isinstance(rec, Schema):
                    out.schemas[rec.id] = rec
                elif isinstance(rec, Channel):
                    out.channels[rec.id] = rec
                elif isinstance(rec, Message):
                    out.messages.append(rec)
                elif isinstance(rec, Metadata):
                    out.metadata.append(rec)
                elif isinstance(rec, Attachment):
                    out.attachments.append(rec)
                elif isinstance(rec, Chunk):  # messages=False: chunks are skipped undecoded
                    pass
        except Exception:  # noqa: BLE001 - a truncated tail ends the readable part, by design
            pass
    return out


def readable_messages(mcap_file: Path) -> tuple[dict[int, Schema], dict[int, Channel], list[Message]]:
    """Schemas, channels and messages that can be read from a possibly truncated MCAP file."""
    r = readable_records(mcap_file)
    return r.schemas, r.channels, r.messages


def bag_records(bag: str | Path) -> tuple[list[tuple[str, dict[str, str]]], list[tuple[str, str, bytes]]]:
    """The MCAP metadata records ``(name, map)`` and attachments ``(name, media type, data)`` of a bag, in file order.

    A finished file is read through its summary (indexes); a file a killed recorder left
    (no summary) is scanned from its start, chunks skipped.
    """
    from mcap.reader import make_reader

    bag = Path(bag)
    files = sorted(bag.glob("*.mcap")) if bag.is_dir() else [bag]
    if not files:
        raise BagError(f"no .mcap file in {bag}")
    metas: list[tuple[str, dict[str, str]]] = []
    atts: list[tuple[str, str, bytes]] = []
    for path in files:
        try:
            with open(path, "rb") as f:
                reader = make_reader(f)
                if reader.get_summary() is None:
                    raise ValueError("no summary")
                metas += [(m.name, dict(m.metadata)) for m in reader.iter_metadata()]
                atts += [(a.name, a.media_type, bytes(a.data)) for a in reader.iter_attachments()]
        except Exception:  # noqa: BLE001 - no summary or index (killed recorder): scan what is there
            r = readable_records(path, messages=False)
            metas += [(m.name, dict(m.metadata)) for m in r.metadata]
            atts += [(a.name, a.media_type, bytes(a.data)) for a in r.attachments]
    return metas, atts


def recover(bag: str | Path) -> Path:
    """Rebuild a complete bag from what a killed recorder left: returns the new bag's path.

    The new bag is ``<bag>_recovered`` beside the original, which is left untouched.
    """
    bag = Path(bag)
    files = sorted(bag.glob("*.mcap"))
    if not files:
        raise BagError(f"no .mcap file in {bag}")
    r = readable_records(files[0])
    schemas, channels, messages = r.schemas, r.channels, r.messages
    out = BagWriter(bag.parent, f"{bag.name}_recovered", min_free_bytes=0)
    meta_file = bag / "metadata.yaml"
    if meta_file.exists():  # a killed recorder leaves none; a recovered copy of a closed bag keeps it
        out.custom_data.update(yaml.safe_load(meta_file.read_text())["rosbag2_bagfile_information"].get("custom_data") or {})
    for m in r.metadata:  # written at the start, outside the chunks: what made the bag survives the kill
        if m.name == SUMMARY_RECORD:
            out.custom_data.update(m.metadata)
        elif m.name != "rosbag2":
            out.add_metadata(m.name, dict(m.metadata))
    for a in r.attachments:
        out.add_attachment(a.name, bytes(a.data), a.media_type, a.log_time)
    by_channel: dict[int, Topic] = {}
    for cid, ch in sorted(channels.items()):
        sc = schemas[ch.schema_id]
        qos = yaml.safe_load(ch.metadata.get("offered_qos_profiles", "[]")) or []
        by_channel[cid] = out.add_topic(ch.topic, sc.name, qos, ch.metadata.get("topic_type_hash", ""), definition=sc.data.decode())
    for m in messages:
        out.write(by_channel[m.channel_id], m.data, m.log_time)
    return out.close()


@dataclass
class BagSummary:
    """Counts of a bag directory as its metadata.yaml states them."""

    path: Path
    counts: dict[str, int] = field(default_factory=dict)
    start_ns: int = 0
    duration_ns: int = 0
    custom: dict[str, str] = field(default_factory=dict)


def read_metadata(bag: str | Path) -> BagSummary:
    """Parse a bag's metadata.yaml."""
    bag = Path(bag)
    info = yaml.load((bag / "metadata.yaml").read_text(encoding="utf-8"), Loader=_YAML_LOADER)["rosbag2_bagfile_information"]
    counts = {t["topic_metadata"]["name"]: t["message_count"] for t in info["topics_with_message_count"]}
    return BagSummary(bag, counts, info["starting_time"]["nanoseconds_since_epoch"], info["duration"]["nanoseconds"], info.get("custom_data") or {})


# ------------------------------------------------------------ fast reading
_MAGIC = b"\x89MCAP0\r\n"
_SCHEMA, _CHANNEL, _MESSAGE, _CHUNK, _DATA_END = 0x03, 0x04, 0x05, 0x06, 0x0F
_HEAD, _U16, _U32, _U64 = struct.Struct("<BQ"), struct.Struct("<H"), struct.Struct("<I"), struct.Struct("<Q")


def _string(buf: bytes, at: int) -> tuple[str, int]:
    n = _U32.unpack_from(buf, at)[0]
    return buf[at + 4 : at + 4 + n].decode("utf-8"), at + 4 + n


def _decompress(compression: str, data: bytes, size: int) -> bytes:
    if compression == "":
        return data
    if compression == "zstd":
        import zstandard

        return zstandard.ZstdDecompressor().decompress(data, max_output_size=size)
    if compression == "lz4":
        import lz4.frame

        return lz4.frame.decompress(data)
    raise BagError(f"unknown chunk compression {compression!r}")


def raw_messages(mcap_file: Path, topics: set[str]) -> list[tuple[Schema | None, Channel, bytes]]:
    """The messages of ``topics`` in a finished MCAP file, in file order, as ``(schema, channel, CDR bytes)``.

    What ``mcap``'s reader gives for ``iter_messages(topics=..., log_time_order=False)``
    (``test_recorder`` compares them), read with ``struct`` and slices instead of a record
    object per message: the records are walked once, chunks decompressed, the messages of
    other channels skipped by their length.
    """
    data = Path(mcap_file).read_bytes()
    if data[:8] != _MAGIC:
        raise BagError(f"{mcap_file} is not an MCAP file")
    schemas: dict[int, Schema] = {}
    wanted: dict[int, tuple[Schema | None, Channel]] = {}
    out: list[tuple[Schema | None, Channel, bytes]] = []

    def walk(b: bytes, at: int) -> bool:  # False at the end of the data section
        end = len(b)
        while at + 9 <= end:
            op, n = _HEAD.unpack_from(b, at)
            a, z = at + 9, at + 9 + n
            at = z
            if op == _MESSAGE:
                got = wanted.get(_U16.unpack_from(b, a)[0])
                if got is not None:
                    out.append((*got, b[a + 22 : z]))
            elif op == _CHUNK:
                compression, c = _string(b, a + 28)
                walk(_decompress(compression, b[c + 8 : c + 8 + _U64.unpack_from(b, c)[0]], _U64.unpack_from(b, a + 16)[0]), 0)
            elif op == _SCHEMA:
                name, c = _string(b, a + 2)
                encoding, c = _string(b, c)
                sid = _U16.unpack_from(b, a)[0]
                schemas[sid] = Schema(id=sid, name=name, encoding=encoding, data=b[c + 4 : c + 4 + _U32.unpack_from(b, c)[0]])
            elif op == _CHANNEL:
                topic, c = _string(b, a + 4)
                if topic in topics:
                    cid, sid = _U16.unpack_from(b, a)[0], _U16.unpack_from(b, a + 2)[0]
                    ch = Channel(id=cid, schema_id=sid, topic=topic, message_encoding=_string(b, c)[0], metadata={})
                    wanted[cid] = (schemas.get(sid), ch)
            elif op == _DATA_END:
                return False
        return True

    walk(data, 8)
    return out
