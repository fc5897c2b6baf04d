"""Runs read from recorded bags (:func:`read_bag`, no ROS needed) and their metrics tables (:func:`write_tables`).

Each bag is read with the ``mcap`` reader (the per-tick samples from their CDR bytes, the
trajectory with ``mcap-ros2-support``'s decoder), its series rebuilt from the stamps with the
same code the live monitor uses (:func:`hexrotor_control.graph.series.series_from_values`), and scored
with :func:`hexrotor_sim.metrics.score`. Several bags are compared side by side (one per
controller pair): ``metrics.md``, ``metrics.csv``, ``metrics.json``; the figures are
:mod:`hexrotor_control.tools.analysis.figures`'.
"""

from __future__ import annotations

import csv
import json
import math
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hexrotor_control.graph.bag import BagError
from hexrotor_control.graph.bag_read import raw_messages, read_metadata
from hexrotor_control.graph.provenance import BagOrigin, read_origin
from hexrotor_control.graph.series import BYTES_TOPICS, SERIES_TOPICS, from_msg_time, message_values, sample_values, series_from_values
from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.laws.params import DEFAULT_PRESET
from hexrotor_control.runner.run import RunResult, score_series
from hexrotor_sim import paper_statistics as ps
from hexrotor_sim.scenarios.schema import Scenario


@dataclass
class BagRun:
    """One vehicle's run read from a bag."""

    path: Path
    label: str
    scenario: str
    position_controller: str
    attitude_controller: str
    series: dict[str, np.ndarray]
    metrics: dict[str, float] = field(default_factory=dict)
    counts: dict[str, int] = field(default_factory=dict)
    scenario_spec: Scenario | None = None  # the scenario as the bag carries it
    origin: BagOrigin | None = None  # what made the bag


def read_series_messages(bag: Path, namespace: str = "") -> tuple[dict[str, dict[int, object]], dict[str, int]]:
    """A bag's series messages for one vehicle (``namespace``), as their ``message_values``, keyed by topic and stamp; counts per topic.

    The bag's records are walked once (:func:`~hexrotor_control.graph.bag_read.raw_messages`);
    the fixed-layout samples are read from their bytes (:func:`~hexrotor_control.graph.series.sample_values`),
    the trajectory with ``mcap-ros2-support``'s decoder; in file order (the order the recorder
    received them), the first of a re-sent stamp kept, as the monitor keeps it.
    """
    from mcap_ros2.decoder import DecoderFactory

    prefix = f"/{namespace.strip('/')}/" if namespace.strip("/") else "/"
    wanted = {prefix + t: t for t in SERIES_TOPICS}
    by_stamp: dict[str, dict[int, object]] = defaultdict(dict)
    counts: dict[str, int] = defaultdict(int)
    factory = DecoderFactory()
    decoders: dict[int, object] = {}
    for mcap_file in sorted(bag.glob("*.mcap")):
        for schema, channel, data in raw_messages(mcap_file, set(wanted)):
            rel = wanted[channel.topic]
            counts[rel] += 1
            if rel in BYTES_TOPICS:
                ns, values = sample_values(rel, data)
            else:
                decode = decoders.get(channel.id) or decoders.setdefault(channel.id, factory.decoder_for(channel.message_encoding, schema))
                msg = decode(data)
                ns, values = from_msg_time(msg.header.stamp), message_values(rel, msg)
            by_stamp[rel].setdefault(ns, values)
    return by_stamp, counts


def read_bag(bag: str | Path, namespace: str = "") -> BagRun:
    """Decode a bag's messages for one vehicle (``namespace``) and score the run."""
    bag = Path(bag)
    if not (bag / "metadata.yaml").exists():
        raise BagError(f"{bag} is not a bag directory (no metadata.yaml); a killed recording can be rebuilt with hexrotor-bag recover")
    info = read_metadata(bag)
    by_stamp, counts = read_series_messages(bag, namespace)
    if not by_stamp["odometry"]:
        prefix = f"/{namespace.strip('/')}/" if namespace.strip("/") else "/"
        raise BagError(f"{bag} has no {prefix}odometry messages")
    custom = info.custom
    origin = read_origin(bag)
    sc = origin.scenario()  # the scenario file the bag carries (a bag alone is enough)
    series = series_from_values(by_stamp)
    pc, ac = custom.get("position_controller", "?"), custom.get("attitude_controller", "?")
    run = BagRun(bag, f"{pc}+{ac}" if pc != "-" else ac, sc.name, pc, ac, series, counts=dict(counts), scenario_spec=sc, origin=origin)
    run.metrics = score_series(series, sc)
    run.metrics.update(ps.paper_statistics(series, sc.is_attitude_only, sc.metrics.transient))  # the paper's box-plot statistics
    return run


def run_result(run: BagRun) -> RunResult:
    """A bag's run as the runner's result: :func:`hexrotor_control.runner.run.format_table` prints it as the bringup does.

    Its status is ``ok`` when the bag holds every attitude tick of the scenario (the bag's
    own attitude rate when it carries the attitude node's parameters), ``incomplete`` otherwise.
    """
    params = run.origin.node_parameters("attitude_node") if run.origin else None
    rate = float((params or {}).get("attitude_rate", LoopConfig.from_file(DEFAULT_PRESET).attitude_rate))
    expected = round(run.scenario_spec.duration * rate)
    ticks = len(run.series["t"])
    status = "ok" if ticks >= expected else f"incomplete: {ticks} of {expected} ticks"
    res = RunResult(run.scenario, run.position_controller, run.attitude_controller, status, run.series)
    res.metrics = run.metrics
    return res


# ------------------------------------------------------------------- tables
TABLE_KEYS = [
    ("pos_max_x", "max ex (m)", "{:.4f}"), ("pos_max_y", "max ey (m)", "{:.4f}"), ("pos_max_z", "max ez (m)", "{:.4f}"),
    ("pos_rms_x", "rms ex (m)", "{:.4f}"), ("pos_rms_y", "rms ey (m)", "{:.4f}"), ("pos_rms_z", "rms ez (m)", "{:.4f}"),
    ("att_max_roll_deg", "max e_roll (deg)", "{:.3f}"), ("att_max_pitch_deg", "max e_pitch (deg)", "{:.3f}"),
    ("att_max_yaw_deg", "max e_yaw (deg)", "{:.3f}"), ("att_settle_roll_s", "settle roll (s)", "{:.3f}"),
    ("pos_input_peak_x", "peak ux (m/s2)", "{:.1f}"), ("pos_input_peak_x_t", "at (s)", "{:.2f}"),
    ("att_input_peak_roll", "peak roll input (rad/s2)", "{:.2f}"), ("att_input_peak_roll_t", "at (s)", "{:.2f}"),
    ("rotor_tv_rate", "rotor TV ((rad/s)/s)", "{:.0f}"),
]  # fmt: skip


def table(runs: list[BagRun]) -> str:
    """Markdown table, one row per bag."""
    keys = [k for k in TABLE_KEYS if any(k[0] in r.metrics for r in runs)]
    out = ["| bag | scenario | position | attitude | " + " | ".join(k[1] for k in keys) + " |", "|" + "---|" * (4 + len(keys))]
    for r in runs:
        cells = []
        for key, _, fmt in keys:
            v = r.metrics.get(key)
            cells.append("-" if v is None or (isinstance(v, float) and math.isnan(v)) else fmt.format(v))
        out.append(f"| {r.path.name} | {r.scenario} | {r.position_controller} | {r.attitude_controller} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def write_tables(runs: list[BagRun], out: Path) -> None:
    """metrics.md, metrics.csv and metrics.json in ``out``."""
    (out / "metrics.md").write_text(table(runs) + "\n", encoding="utf-8")
    keys = sorted({k for r in runs for k in r.metrics})
    with open(out / "metrics.csv", "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["bag", "scenario", "position_controller", "attitude_controller", *keys])
        for r in runs:
            w.writerow([r.path.name, r.scenario, r.position_controller, r.attitude_controller, *(r.metrics.get(k, "") for k in keys)])
    doc = [{"bag": r.path.name, "scenario": r.scenario, "position_controller": r.position_controller, "attitude_controller": r.attitude_controller,
            "metrics": {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in r.metrics.items()}} for r in runs]  # fmt: skip
    (out / "metrics.json").write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
