"""Section h: what publisher admission costs the lockstep graph (``hexrotor-bench --admission``).

The four flight nodes in one process (EventsExecutor), the 10 s helix in lockstep, flown in
turns with admission on (every guarded input taken through
:class:`~hexrotor_control.graph.admission.GuardedSubscription`, each sample's publisher GID
checked) and off (``admission: false``: plain rclpy subscriptions); the best step rate of
each, and the ratio on / off; and what one refused sample costs (:func:`refusal_cost`).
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
    out = {"duration": duration, "runs": runs, "on": best["on"], "off": best["off"], "ratio": best["on"] / best["off"], "pair_median": pairs[len(pairs) // 2]}
    out["refusal"] = refusal_cost(domain + 2 * repeats)
    return out


def refusal_cost(domain: int, n: int = 5000) -> dict:
    """Per sample: a foreign sample taken and refused by a guarded input, against rclpy's own take of a raw sample, us.

    One process: an intruder node publishes ``n`` rotor commands, read by a guarded and a
    plain subscription of a ``sim_node`` that nothing spins; once delivered, both readers'
    histories are taken empty in a timed loop (the take, the GID and the decision; rclpy's take).
    """
    import time

    import rclpy
    from rclpy.context import Context
    from rclpy.node import Node
    from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import JointState

    from hexrotor_control.graph.messages import motor_bytes
    from hexrotor_control.graph.node import GraphNode

    q = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_ALL)
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain)
    try:
        rx, rogue = GraphNode("sim_node", context=ctx), Node("rogue", context=ctx)
        guarded = rx.guarded_subscription(JointState, "command/motor_speed", lambda d: None, q, ("attitude_node",), raw=True)
        plain = rx.create_subscription(JointState, "command/motor_speed", lambda d: None, q, raw=True)
        pub = rogue.create_publisher(JointState, "command/motor_speed", q)
        end = time.monotonic() + 30.0
        while pub.get_subscription_count() < 2 and time.monotonic() < end:
            time.sleep(0.01)
        data = motor_bytes(1, [100.0] * 6)
        for _ in range(n):
            pub.publish(data)
        time.sleep(2.0)  # delivered into both readers' histories
        rx.gate.refresh()
        t = time.perf_counter()
        while guarded.take_data() is not None or sum(rx.gate.refused.get("/command/motor_speed", {}).values()) < n and time.perf_counter() - t < 10:
            pass
        refused = sum(rx.gate.refused.get("/command/motor_speed", {}).values())
        guarded_us = (time.perf_counter() - t) / max(refused, 1) * 1e6
        taken, t = 0, time.perf_counter()
        while plain.handle.take_message(JointState, True) is not None:
            taken += 1
        plain_us = (time.perf_counter() - t) / max(taken, 1) * 1e6
        rx.destroy_node()
        rogue.destroy_node()
        return {"refused": refused, "refused_us": guarded_us, "rclpy_taken": taken, "rclpy_take_us": plain_us}
    finally:
        rclpy.shutdown(context=ctx)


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
        *_refusal_lines(a.get("refusal")),
    ]


def _refusal_lines(r: dict | None) -> list[str]:
    if not r:
        return []
    return [
        f"A foreign sample costs {r['refused_us']:.2f} us to take and refuse (the take through `ctypes`, its GID, the decision; {r['refused']} samples"
        f" of an intruder in one process), against {r['rclpy_take_us']:.2f} us for rclpy's own take of a raw sample ({r['rclpy_taken']} samples):"
        " what a flood costs a node above the DDS layer.",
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
