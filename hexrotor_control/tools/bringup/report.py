"""What a bringup reports besides the metrics: published vs recorded, exits, wall clock, timing.

:func:`traffic` (published vs recorded), :func:`describe_exit` (how a node ended), the
wall-clock summary, and where the wall time goes (``--timing``: :class:`Timeline`).
"""

from __future__ import annotations

import math
import signal
import time

from hexrotor_control.graph.timing import process_started_at


def sim_timing(stats: list[dict]) -> dict:
    """The sim's timing (:meth:`SimNode.timing`: latency, late commands, wall time) among nodes' stats; {} when none has it."""
    return next((st["timing"] for st in stats if "latency" in st.get("timing", {})), {})


def _mark(timeline: Timeline | None, phase: str) -> None:
    if timeline is not None:
        timeline.mark(phase)


class Timeline:
    """Where a bringup's wall time goes, phase by phase (``--timing``), on ``time.monotonic()`` (one clock for every process).

    Marks are taken in this process; the sim's tick 0 and last tick, and each node's start-up
    (its process start, its constructor done) come from the nodes' stats.
    """

    def __init__(self) -> None:
        self.started = process_started_at()
        self.marks: list[tuple[str, float]] = []

    def mark(self, phase: str) -> None:
        """The phase that ends now."""
        self.marks.append((phase, time.monotonic()))

    def phases(self, stats: list[dict]) -> list[tuple[str, float, float]]:
        """``(phase, start, end)`` in s from the command's start, in order, the sim's tick 0 and end placed among them."""
        sim = sim_timing(stats)
        events = list(self.marks)
        if math.isfinite(sim.get("tick0_at", math.nan)):
            events += [("start-up: nodes up, matched, observers ready, tick 0 out", sim["tick0_at"]), ("flight: tick 0 to the last tick", sim["end_at"])]
        events.sort(key=lambda e: e[1])
        out, last = [], self.started
        for name, at in events:
            out.append((name, last - self.started, at - self.started))
            last = at
        return out

    def report(self, stats: list[dict], sim_s: float) -> tuple[str, dict]:
        """The phases as text and as a dict (``--timing-json``): start-up to the first tick, flight, start to exit."""
        phases = self.phases(stats)
        end = time.monotonic() - self.started
        sim = sim_timing(stats)
        first = sim.get("tick0_at", math.nan) - self.started
        lines = [f"{'phase':<62} {'from (s)':>9} {'took (s)':>9}"]
        lines += [f"{name:<62} {a:9.3f} {b - a:9.3f}" for name, a, b in phases]
        nodes = {}
        for st in stats:
            su = st.get("start_up")
            if su and math.isfinite(su.get("built", math.nan)):
                name = st["node"].rsplit("/", 1)[-1]
                nodes[name] = {k: su[k] - self.started for k in ("process", "created", "built") if math.isfinite(su.get(k, math.nan))}
        for name, su in sorted(nodes.items(), key=lambda kv: kv[1]["built"]):
            where = f"process from {su['process']:.3f} s, " if "process" in su and su["process"] > 0.05 else ""
            lines.append(f"  {name}: {where}constructor {su.get('created', math.nan):.3f}-{su['built']:.3f} s")
        rtf = sim_s / end if end > 0 else math.nan
        lines.append(f"start-up to the first tick {first:.2f} s; {sim_s:.2f} s simulated / {end:.2f} s from start to exit = {rtf:.2f}x")
        doc = {
            "phases": [{"phase": n, "from_s": a, "took_s": b - a} for n, a, b in phases],
            "nodes": nodes,
            "first_tick_s": first,
            "flight_s": sim.get("wall_s", math.nan),
            "total_s": end,
            "sim_s": sim_s,
            "start_to_exit_rtf": rtf,
        }
        return "\n".join(lines), doc


def _counts(stats: list[dict]) -> tuple[dict[str, int], dict[str, int] | None, dict[str, int] | None, str | None]:
    """Per topic: published (every node's sum), received by the recorder, written to the bag (None when unknown); the bag's path."""
    published: dict[str, int] = {}
    received = written = bag = None
    for st in stats:
        for topic, n in st.get("published", {}).items():
            published[topic] = published.get(topic, 0) + n
        if "recorded" in st:
            received, written, bag = st["recorded"], st.get("written"), st.get("bag")
    return published, received, written, bag


def refused_publishers(stats: list[dict]) -> list[str]:
    """One line per publisher a node refused (:mod:`hexrotor_control.graph.admission`): who, on which topic, how many, refused by whom.

    ``refused: /rogue on command/motor_speed: 2500 messages (sim_node 2500)``; empty when
    every sample came from the graph's own publishers.
    """
    by: dict[tuple[str, str], dict[str, int]] = {}
    for st in stats:
        node = st.get("node", "?").rsplit("/", 1)[-1]
        for topic, per in st.get("refused", {}).items():
            for who, n in per.items():
                by.setdefault((who, topic), {})[node] = n
    lines = []
    for (who, topic), nodes in sorted(by.items()):
        each = ", ".join(f"{k} {v}" for k, v in sorted(nodes.items()))
        lines.append(f"refused: {who} on {topic}: {max(nodes.values())} messages ({each})")
    return lines


def traffic(stats: list[dict]) -> tuple[str, bool, str | None]:
    """Published vs recorded per topic as a markdown table; True when they are all equal.

    Returns the table, the verdict and the bag path (None when nothing was recorded).
    ``/tf`` is derived by the recorder from odometry and is listed apart.
    """
    published, recorded, written, bag = _counts(stats)
    if recorded is None:
        return "", True, None
    rows = ["| topic | published | in the bag |", "|---|---|---|"]
    ok = not mismatches(published, recorded, written)
    for topic in sorted(set(published) | set(recorded)):
        if topic == "/tf":
            continue
        pub, rec = published.get(topic, 0), recorded.get(topic, 0)
        rows.append(f"| {topic} | {pub} | {rec}{'' if pub == rec else '  <- MISMATCH'} |")
    if "/tf" in recorded:
        rows.append(f"| /tf (derived from odometry) | - | {recorded['/tf']} |")
    return "\n".join(rows), ok, bag


def mismatches(published: dict[str, int], received: dict[str, int], written: dict[str, int] | None = None) -> list[str]:
    """One line per topic whose counts differ: published, received by the recorder and written to the bag.

    ``written`` (the bag's own per-topic counts) is left out of the lines when unknown (a
    recorder's stats without it). ``/tf`` is the recorder's own, published by no node.
    """
    lines = []
    for topic in sorted(set(published) | set(received) | set(written or ())):
        if topic == "/tf":
            continue
        pub, rec = published.get(topic, 0), received.get(topic, 0)
        wrote = None if written is None else written.get(topic, 0)
        if pub != rec or (wrote is not None and wrote != pub):
            parts = [f"published {pub}", f"received by the recorder {rec}"] + ([] if wrote is None else [f"written to the bag {wrote}"])
            lines.append(f"{topic}: {', '.join(parts)}")
    return lines


def traffic_error(stats: list[dict]) -> str:
    """The bringup's error when the bag does not hold every published message, naming each topic that differs and its counts."""
    published, received, written, _ = _counts(stats)
    lines = mismatches(published, received or {}, written)
    return "\n".join(["error: the bag does not hold every published message" + (":" if lines else ""), *(f"  {line}" for line in lines)])


def describe_exit(code: int) -> str:
    """``exited with code 1`` / ``was killed by SIGKILL``."""
    if code < 0:
        try:
            return f"was killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"was killed by signal {-code}"
    return f"exited with code {code}"


def wall_clock_summary(monitor, expected: int, sim_timing: dict) -> str:  # noqa: ANN001
    """``wall clock: the attitude loop answered N of M ticks``, and when some are missing, where they went.

    A tick is missing from the monitor's series either because the loop did not answer it in
    time (the sim counts those, ``late_commands``) or because the monitor did not hear it;
    the first and last rotor-command stamps heard, and the gaps between, tell which.
    """
    import numpy as np

    ticks = monitor.ticks()
    line = f"wall clock: the attitude loop answered {ticks} of {expected} ticks"
    if ticks >= expected:
        return line
    heard = sorted(monitor.by_stamp.get("command/motor_speed", {}))
    late = sim_timing.get("late_commands")
    why = [f"the sim held the last command for {late} late ones" if late is not None else "no timing from the sim"]
    if heard:
        steps = np.diff(heard)
        gaps = int(np.count_nonzero(steps > 1.5 * steps.min())) if len(steps) else 0
        span = f"{heard[0] / 1e9:.3f}-{heard[-1] / 1e9:.3f} s"
        why.append(f"the monitor heard {len(heard)} rotor commands stamped {span} with {gaps} gap{'' if gaps == 1 else 's'}")
    else:
        why.append("the monitor heard no rotor command")
    return f"{line} ({'; '.join(why)})"
