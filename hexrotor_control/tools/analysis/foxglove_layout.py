"""The Foxglove layout for hexrotor bags, generated (``docs/foxglove_layout.json``).

    python -m hexrotor_control.tools.analysis.foxglove_layout --out docs/foxglove_layout.json

Open a bag in Foxglove, then *Layout -> Import from file*. The layout has a 3-D panel
(``/tf`` world -> base_link and ``/reference_path``) and plots of each axis against its
reference, attitude against its setpoint, rotor speeds, the GA-STSMC gains and the TA-SMRC
disturbance estimate. Every plot uses the message header stamp (sim time), not the receive
time, so a lockstep run plays at its simulated pace. ``test/test_recorder.py`` checks that
every path of the layout resolves on a recorded bag.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

COLORS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b")


def _plot(title: str, paths: list[tuple[str, str]]) -> dict:
    return {
        "title": title,
        "paths": [
            {"value": v, "enabled": True, "timestampMethod": "headerStamp", "label": label, "color": COLORS[i % len(COLORS)]}
            for i, (v, label) in enumerate(paths)
        ],
        "showXAxisLabels": True,
        "showYAxisLabels": True,
        "showLegend": True,
        "legendDisplay": "floating",
        "isSynced": True,
        "xAxisVal": "timestamp",
    }


def layout(namespace: str = "") -> dict:
    """The layout as a dict; topics under ``/<namespace>`` when given."""
    ns = f"/{namespace.strip('/')}" if namespace.strip("/") else ""
    axes = ("x", "y", "z")
    panels = {
        "3D!scene": {
            "followTf": "base_link",
            "followMode": "follow-position",
            "scene": {"transforms": {"showLabel": True, "axisScale": 0.5}},
            "transforms": {"frame:world": {"visible": True}, "frame:base_link": {"visible": True}},
            "topics": {f"{ns}/reference_path": {"visible": True, "lineWidth": 0.03, "gradient": ["#00ff00ff", "#00ff00ff"]}},
            "cameraState": {"distance": 8, "perspective": True, "phi": 55, "thetaOffset": 45, "targetOffset": [0, 0, 0]},
        },
        **{
            f"Plot!{a}": _plot(
                f"{a} vs reference (m)",
                [(f"{ns}/odometry.pose.pose.position.{a}", a), (f"{ns}/command/trajectory.points[0].transforms[0].translation.{a}", f"{a} ref")],
            )
            for a in axes
        },
        "Plot!attitude": _plot(
            "attitude vs setpoint (rad)",
            [(f"{ns}/debug/attitude/euler.vector.{c}", n) for c, n in zip(axes, ("roll", "pitch", "yaw"))]
            + [(f"{ns}/debug/attitude/setpoint.vector.{c}", f"{n} setpoint") for c, n in zip(axes, ("roll", "pitch", "yaw"))],
        ),
        "Plot!rotors": _plot("rotor speed commands (rad/s)", [(f"{ns}/command/motor_speed.velocity[{i}]", f"rotor {i + 1}") for i in range(6)]),
        "Plot!gains": _plot(
            "GA-STSMC gains",
            [(f"{ns}/debug/attitude/k1.vector.{c}", f"k1 {c}") for c in axes] + [(f"{ns}/debug/attitude/k2.vector.{c}", f"k2 {c}") for c in axes],
        ),
        "Plot!estimate": _plot("TA-SMRC disturbance estimate (m/s^2)", [(f"{ns}/debug/position/disturbance_estimate.vector.{c}", f"d_hat {c}") for c in axes]),
    }
    tree = {
        "direction": "row",
        "first": {"direction": "column", "first": "3D!scene", "second": "Plot!attitude", "splitPercentage": 60},
        "second": {
            "direction": "column",
            "first": {
                "direction": "column",
                "first": "Plot!x",
                "second": {"direction": "column", "first": "Plot!y", "second": "Plot!z"},
                "splitPercentage": 33,
            },
            "second": {"direction": "row", "first": "Plot!rotors", "second": {"direction": "column", "first": "Plot!gains", "second": "Plot!estimate"}},
        },
        "splitPercentage": 45,
    }
    return {"configById": panels, "globalVariables": {}, "userNodes": {}, "linkedGlobalVariables": [], "playbackConfig": {"speed": 1}, "layout": tree}


def plotted_paths(doc: dict) -> list[str]:
    """Every message path the layout's plots read."""
    return [p["value"] for cfg in doc["configById"].values() for p in cfg.get("paths", [])]


def main(argv: list[str] | None = None) -> int:
    """Write the layout JSON."""
    ap = argparse.ArgumentParser(prog="python -m hexrotor_control.tools.analysis.foxglove_layout")
    ap.add_argument("--out", default="docs/foxglove_layout.json")
    ap.add_argument("--namespace", default="")
    a = ap.parse_args(argv)
    Path(a.out).write_text(json.dumps(layout(a.namespace), indent=2) + "\n", encoding="utf-8")
    print(f"layout written to {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
