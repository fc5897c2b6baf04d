"""hexrotor-analyze: metrics tables and figures from recorded bags (no ROS needed).

    hexrotor-analyze BAG [BAG ...] --out DIR

Each bag is read with the ``mcap`` reader (the per-tick samples from their CDR bytes, the
trajectory with ``mcap-ros2-support``'s decoder), its series rebuilt from the stamps with the
same code the live monitor uses (:func:`hexrotor_control.graph.series.series_from_values`), and scored
with :func:`hexrotor_sim.metrics.score`. Several bags are compared side by side (one per
controller pair). Writes ``metrics.md``, ``metrics.csv``, ``metrics.json`` and PNG figures
corresponding to the paper's Figs. 5-18:

============================  ==========================================================
``tracking.png``              position per axis vs reference (Figs. 5, 12)
``error_box.png``             box plots of the position error per axis, whole run (Figs. 6-8)
``attitude_error_box.png``    box plots of the attitude error per axis, whole run (Figs. 11-13)
``attitude.png``              roll / pitch / yaw vs setpoint (Figs. 10, 15)
``gains.png``                 GA-STSMC gains k1, k2 per axis (Fig. 9)
``position_input.png``        position-law output u - g e3 per axis (Fig. 17)
``attitude_input.png``        attitude-law output tau / I per axis (Fig. 18)
``trajectory_3d.png``         3-D path vs reference (Fig. 14)
``rotors.png``                the six rotor speed commands
``disturbance.png``           TA-SMRC's disturbance estimate d_hat vs the scenario's d_v
============================  ==========================================================
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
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
from hexrotor_control.runner.run import RunResult, format_table, score_series
from hexrotor_sim import paper_statistics as ps
from hexrotor_sim.plant.vehicle import nominal_airframe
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


# ------------------------------------------------------------------ figures
AXES = ("x", "y", "z")
ATT = ("roll", "pitch", "yaw")


def box_figure(plt, runs: list[BagRun], key: str, axes: tuple[str, ...], scale: float, unit: str, title: str) -> None:  # noqa: ANN001
    """Box plots of one error series per axis, a box per run, as the paper's Figs. 6-8 and 11-13 (a new current figure).

    Drawn from :func:`hexrotor_sim.metrics.box_stats` (the numbers the report prints): median,
    quartiles as MATLAB's ``prctile``, whiskers at the last samples within 1.5 IQR, the samples
    beyond drawn as outliers; the whole run.
    """
    fig, ax = plt.subplots(1, len(axes), figsize=(12, 4.2))
    for j, a in enumerate(axes):
        stats = []
        for r in runs:
            e = r.series[key][:, j] * scale
            st = ps.box_stats(e[np.isfinite(e)])
            st["label"] = r.label
            stats.append(st)
        ax[j].bxp(stats, showfliers=True, flierprops={"marker": "+", "markersize": 4, "markeredgecolor": "tab:red", "alpha": 0.5})
        ax[j].set_title(f"{a} ({unit})", fontsize=10)
        ax[j].tick_params(axis="x", labelrotation=20, labelsize=8)
        ax[j].grid(alpha=0.3)
    fig.suptitle(f"{title}; whiskers at 1.5 IQR (Tukey), + outliers", fontsize=10)


#: Every figure :func:`figures` draws (the table in the module docstring)
FIGURES = (
    "tracking.png",
    "error_box.png",
    "trajectory_3d.png",
    "position_input.png",
    "disturbance.png",
    "attitude.png",
    "attitude_error_box.png",
    "attitude_input.png",
    "gains.png",
    "rotors.png",
)
#: The figures ``hexrotor-bringup --record`` draws (what the README's main job shows: position, attitude,
#: rotor speeds, adaptive gains, 3-D path); ``hexrotor-analyze`` draws them all, the same PNGs
MAIN_JOB_FIGURES = ("trajectory_3d.png", "tracking.png", "attitude.png", "gains.png", "rotors.png")


def figures(runs: list[BagRun], out: Path, names: tuple[str, ...] | list[str] = FIGURES) -> list[Path]:
    """Write the PNG figures among ``names`` (of :data:`FIGURES`; those the runs have data for); returns their paths.

    Each figure is drawn alone (a figure of its own, closed once saved), so a subset gives the
    same PNGs as the whole set.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    unknown = set(names) - set(FIGURES)
    if unknown:
        raise ValueError(f"no such figure: {', '.join(sorted(unknown))} (figures: {', '.join(FIGURES)})")
    want = set(names).__contains__
    paths: list[Path] = []
    position = [r for r in runs if np.isfinite(r.series["ref_position"]).any()]

    def save(fig, name: str) -> None:  # noqa: ANN001
        fig.tight_layout()
        p = out / name
        fig.savefig(p, dpi=110)
        plt.close(fig)
        paths.append(p)

    r0 = position[0] if position else None
    if position and want("tracking.png"):
        fig, ax = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
        for j, a in enumerate(AXES):
            ax[j].plot(r0.series["t"], r0.series["ref_position"][:, j], "k--", lw=1.5, label="reference")
            for r in position:
                ax[j].plot(r.series["t"], r.series["position"][:, j], lw=1.1, label=r.label)
            ax[j].set_ylabel(f"{a} (m)")
            ax[j].grid(alpha=0.3)
        ax[0].legend(loc="best", fontsize=8)
        ax[-1].set_xlabel("t (s)")
        fig.suptitle(f"Position tracking: {r0.scenario}")
        save(fig, "tracking.png")

    if position and want("error_box.png"):
        box_figure(plt, position, "pos_error", AXES, 1.0, "m", "Position error, whole run (Figs. 6-8)")
        save(plt.gcf(), "error_box.png")

    if position and want("trajectory_3d.png"):
        fig = plt.figure(figsize=(7, 6))
        ax3 = fig.add_subplot(projection="3d")
        ax3.plot(*r0.series["ref_position"].T, "k--", lw=1.5, label="reference")
        for r in position:
            ax3.plot(*r.series["position"].T, lw=1.1, label=r.label)
        ax3.set_xlabel("x (m)")
        ax3.set_ylabel("y (m)")
        ax3.set_zlabel("z (m)")
        ax3.legend(fontsize=8)
        save(fig, "trajectory_3d.png")

    if position and want("position_input.png"):
        fig, ax = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
        for j, a in enumerate(AXES):
            for r in position:
                ax[j].plot(r.series["t"], r.series["force"][:, j] - (9.8 if j == 2 else 0.0), lw=1.0, label=r.label)
            ax[j].set_ylabel(f"u{a} (m/s$^2$)")
            ax[j].grid(alpha=0.3)
        ax[0].legend(fontsize=8)
        ax[-1].set_xlabel("t (s)")
        fig.suptitle("Position control input u - g e3")
        save(fig, "position_input.png")

    if position and want("disturbance.png"):
        smrc = [r for r in position if np.isfinite(r.series["disturbance_estimate"]).any()]
        if smrc:
            sc = smrc[0].scenario_spec.compile()
            fig, ax = plt.subplots(3, 1, figsize=(9, 6), sharex=True)
            for j, a in enumerate(AXES):
                t = smrc[0].series["t"]
                ax[j].plot(t, sc.acceleration.sample(t)[:, j], "k--", lw=1.3, label="d_v (scenario)")
                for r in smrc:
                    ax[j].plot(r.series["t"], r.series["disturbance_estimate"][:, j], lw=1.1, label=f"d_hat {r.label}")
                ax[j].set_ylabel(f"{a} (m/s$^2$)")
                ax[j].grid(alpha=0.3)
            ax[0].legend(fontsize=8)
            ax[-1].set_xlabel("t (s)")
            fig.suptitle("Disturbance estimate of TA-SMRC")
            save(fig, "disturbance.png")

    if want("attitude.png"):
        fig, ax = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
        for j, a in enumerate(ATT):
            for r in runs:
                line = ax[j].plot(r.series["t"], np.degrees(r.series["euler"][:, j]), lw=1.1, label=r.label)[0]
                ax[j].plot(r.series["t"], np.degrees(r.series["setpoint"][:, j]), "--", lw=0.8, color=line.get_color())
            ax[j].set_ylabel(f"{a} (deg)")
            ax[j].grid(alpha=0.3)
        ax[0].legend(fontsize=8, title="solid: attitude, dashed: setpoint")
        ax[-1].set_xlabel("t (s)")
        save(fig, "attitude.png")

    if want("attitude_error_box.png"):
        box_figure(plt, runs, "att_error", ATT, 180.0 / math.pi, "deg", "Attitude error, whole run (Figs. 11-13)")
        save(plt.gcf(), "attitude_error_box.png")

    if want("attitude_input.png"):
        inertia = np.asarray(nominal_airframe().inertia)
        fig, ax = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
        for j, a in enumerate(ATT):
            for r in runs:
                ax[j].plot(r.series["t"], r.series["torque"][:, j] / inertia[j], lw=1.0, label=r.label)
            ax[j].set_ylabel(f"{a} (rad/s$^2$)")
            ax[j].grid(alpha=0.3)
        ax[0].legend(fontsize=8)
        ax[-1].set_xlabel("t (s)")
        fig.suptitle("Attitude control input tau / I")
        save(fig, "attitude_input.png")

    adaptive = [r for r in runs if "k1" in r.series]
    if adaptive and want("gains.png"):
        fig, ax = plt.subplots(1, 2, figsize=(11, 3.8))
        for r in adaptive:
            for j, a in enumerate(ATT):
                ax[0].plot(r.series["t"], r.series["k1"][:, j], lw=1.1, label=f"{r.label} {a}")
                ax[1].plot(r.series["t"], r.series["k2"][:, j], lw=1.1, label=f"{r.label} {a}")
        for a_, name in zip(ax, ("k1", "k2")):
            a_.set_title(f"GA-STSMC gain {name}")
            a_.set_xlabel("t (s)")
            a_.grid(alpha=0.3)
        ax[0].legend(fontsize=7)
        save(fig, "gains.png")

    if want("rotors.png"):
        fig, ax = plt.subplots(len(runs), 1, figsize=(9, 2.6 * len(runs)), sharex=True, squeeze=False)
        for i, r in enumerate(runs):
            ax[i, 0].plot(r.series["t"], r.series["rotor_cmd"], lw=0.8)
            ax[i, 0].set_ylabel("rad/s")
            ax[i, 0].set_title(f"rotor speed commands: {r.label}", fontsize=9)
            ax[i, 0].grid(alpha=0.3)
        ax[-1, 0].set_xlabel("t (s)")
        save(fig, "rotors.png")
    return paths


def main(argv: list[str] | None = None) -> int:
    """Entry point ``hexrotor-analyze``."""
    ap = argparse.ArgumentParser(prog="hexrotor-analyze", description="Metrics and figures from recorded bags.")
    ap.add_argument("bags", nargs="+", help="bag directories (one per controller pair)")
    ap.add_argument("--out", default="analysis", help="folder for metrics.{md,csv,json} and the PNG figures")
    ap.add_argument("--namespace", default="", help="vehicle namespace inside the bags (e.g. uav1)")
    ap.add_argument("--no-figures", action="store_true", help="tables only")
    a = ap.parse_args(argv)
    try:
        runs = [read_bag(b, a.namespace) for b in a.bags]
    except (BagError, OSError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    write_tables(runs, out)
    print(format_table([run_result(r) for r in runs]))  # the table the bringup prints at the end of a flight
    print()
    print(table(runs))
    if not a.no_figures:
        for p in figures(runs, out):
            print(f"figure: {p}")
    print(f"tables: {out / 'metrics.md'}, {out / 'metrics.csv'}, {out / 'metrics.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
