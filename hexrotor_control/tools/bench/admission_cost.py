"""Section h: what publisher admission costs the lockstep graph (``hexrotor-bench --admission``).

The four flight nodes in one process (EventsExecutor), the 10 s helix in lockstep, flown in
turns with admission on (every guarded input taken through
:class:`~hexrotor_control.graph.admission.GuardedSubscription`, each sample's publisher GID
checked) and off (``admission: false``: plain rclpy subscriptions); the best step rate of
each, and the ratio on / off.
"""

from __future__ import annotations

import re
from pathlib import Path

from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.tools.bench.graph_sections import graph_in_process, step_figures
from hexrotor_control.tools.bench.measuring import scenario_file

HEADING = "## h. Publisher admission"
FLIGHT_NODES = ("sim_node", "trajectory_node", "position_node", "attitude_node")


def bench_admission(domain: int, folder: Path, repeats: int = 3, duration: float = 10.0) -> dict:
    """Step rates with admission on and off, in turns (``repeats`` each, a domain per run); the best of each and the ratio."""
    rate = LoopConfig.from_file("bounded").attitude_rate
    path = scenario_file(folder, duration)
    runs: dict[str, list[float]] = {"on": [], "off": []}
    for i in range(repeats):
        for j, key in enumerate(("on", "off")):
            params = {} if key == "on" else {n: {"admission": False} for n in FLIGHT_NODES}
            stats = graph_in_process(path, "events", domain + 2 * i + j, parameters=params)
            runs[key].append(step_figures(stats, rate)["steps_per_s"])
    best = {k: max(v) for k, v in runs.items()}
    pairs = sorted(on / off for on, off in zip(runs["on"], runs["off"]))
    return {"duration": duration, "runs": runs, "on": best["on"], "off": best["off"], "ratio": best["on"] / best["off"], "pair_median": pairs[len(pairs) // 2]}


def admission_section(a: dict) -> list[str]:
    """Section h of ``docs/performance.md`` from :func:`bench_admission`'s measurements."""
    runs = ", ".join(f"{on:.0f}/{off:.0f}" for on, off in zip(a["runs"]["on"], a["runs"]["off"]))
    return [
        HEADING,
        "",
        f"The {a['duration']:g} s helix in lockstep, the four flight nodes in one process (EventsExecutor), no intruder, flown in turns with"
        " admission on (each guarded input's samples taken through `GuardedSubscription`, the publisher's GID checked before anything else)"
        " and off (`admission: false` on every node: plain rclpy subscriptions); the best step rate of each"
        f" ({len(a['runs']['on'])} runs each). `hexrotor-bench --admission --out docs/performance.md` measures it again and rewrites this section.",
        "",
        "| | steps/s |",
        "|---|---|",
        f"| admission on | {a['on']:.0f} |",
        f"| admission off | {a['off']:.0f} |",
        f"| **ratio on / off** | **{a['ratio']:.3f}** (median of the back-to-back pairs {a['pair_median']:.3f}; runs on/off: {runs}) |",
        "",
    ]


def replace_section(text: str, section: list[str]) -> str:
    """``text`` (a report) with its section h replaced by ``section`` (appended before the notes' section if it has none)."""
    body = "\n".join(section)
    pattern = re.compile(rf"^{re.escape(HEADING)}\n.*?(?=^## |\Z)", re.S | re.M)
    if pattern.search(text):
        return pattern.sub(lambda _: body + "\n", text, count=1)
    notes = text.find("\n## What was tried")
    return text + "\n" + body + "\n" if notes < 0 else text[: notes + 1] + body + "\n" + text[notes + 1 :]
