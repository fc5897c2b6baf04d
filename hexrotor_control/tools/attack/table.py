"""The attack table of ``docs/reliability.md`` (``hexrotor-attack``): each intruder flown against the helix, in each clock mode.

One flight per case: an intruder (:mod:`hexrotor_control.tools.attack.intruder`, a process of
its own named ``rogue``, in the flight's domain) publishing on the listed topics from before
the graph's start to its end, and ``hexrotor-bringup --params tuned --record`` flying the
10 s helix. What the table says of it: the largest position error after the first 2 s (the
bringup's own table), the exit code, the messages the intruder sent and the graph's nodes
refused, whether the bringup's output and the bag's ``/diagnostics`` name the intruder, and
whether ``hexrotor-analyze`` on the bag prints the bringup's table.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from hexrotor_control.tools.attack.intruder import TOPICS

#: (intruder kind, topics): none (the flight the others are measured against), a valid-looking intruder on each input, a malformed flood on all at once
CASES: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("none", ()),
    ("valid", ("command/motor_speed",)),
    ("valid", ("command/attitude", "command/thrust")),
    ("valid", ("command/trajectory",)),
    ("valid", ("command/pose",)),
    ("valid", ("odometry",)),
    ("flood", TOPICS),
)
MODES = ("lockstep", "wall clock")
INTRUDER = "rogue"
START = "begin attack table"
END = "end attack table"


@dataclass
class Flight:
    """One flight of the table."""

    kind: str
    topics: tuple[str, ...]
    mode: str
    code: int
    table: str  # the bringup's metrics table
    error: float  # m, the largest of max ex, ey, ez (after 2 s)
    status: str
    sent: int
    refused: int
    named_in_output: bool
    named_in_diagnostics: bool
    same_table: bool
    output: str = ""


def metrics_table(text: str) -> str:
    """The first markdown table of a command's output (the metrics table the bringup and ``hexrotor-analyze`` print)."""
    lines, seen = [], False
    for line in text.splitlines():
        if line.startswith("|"):
            lines.append(line)
            seen = True
        elif seen:
            break
    return "\n".join(lines)


def _row(table: str) -> dict[str, str]:
    rows = [[c.strip() for c in line.strip("|").split("|")] for line in table.splitlines()]
    return dict(zip(rows[0], rows[2])) if len(rows) >= 3 else {}


def diagnostics_name(bag: Path, who: str) -> bool:
    """True when a ``/diagnostics`` status in ``bag`` counts messages refused from ``who``."""
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.serialization import deserialize_message

    from hexrotor_control.graph.bag_read import raw_messages

    for mcap in sorted(bag.glob("*.mcap")):
        for _, _, data in raw_messages(mcap, {"/diagnostics"}):
            for st in deserialize_message(data, DiagnosticArray).status:
                if any(kv.key.startswith("refused ") and kv.key.endswith(f" from {who}") for kv in st.values):
                    return True
    return False


def fly(kind: str, topics: tuple[str, ...], mode: str, domain: int, folder: Path, timeout: float = 3000.0, extra: tuple[str, ...] = ()) -> Flight:
    """One flight with an intruder (see module docstring); ``extra``: more bringup arguments (``--multi-process``)."""
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    name = f"{kind}_{'_'.join(t.replace('/', '-') for t in topics) if kind == 'valid' else 'all'}_{mode.replace(' ', '_')}"
    intruder = None
    if kind != "none":
        intruder = subprocess.Popen(
            [sys.executable, "-m", "hexrotor_control.tools.attack.intruder", "--kind", kind, "--topics", *topics, "--name", INTRUDER],
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            start_new_session=True,
        )
        time.sleep(1.0)  # it is in the domain before the graph starts
    try:
        cmd = [sys.executable, "-m", "hexrotor_control.tools.cli.bringup", "--params", "tuned", "--record", str(folder), "--no-figures"]
        cmd += ["--bag-name", name, "--domain-id", str(domain), "--timeout", str(timeout), *(["--real-time"] if mode == "wall clock" else []), *extra]
        p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout + 120)
    finally:
        said = ""
        if intruder is not None:
            intruder.send_signal(signal.SIGINT)
            try:
                said, _ = intruder.communicate(timeout=20)
            except subprocess.TimeoutExpired:
                intruder.kill()
                said, _ = intruder.communicate()
    m = re.search(r"(\d+) messages sent", said or "")
    table = metrics_table(p.stdout)
    row = _row(table)
    try:
        error = max(float(row[k]) for k in ("max ex (m)", "max ey (m)", "max ez (m)"))
    except (KeyError, ValueError):
        error = float("nan")
    refused = [int(n) for n in re.findall(rf"^refused: /{INTRUDER} on \S+: (\d+) messages", p.stdout, re.M)]
    bag = folder / name
    same = False
    if bag.is_dir():
        a = subprocess.run(
            [sys.executable, "-m", "hexrotor_control.tools.cli.analyze", str(bag), "--out", str(folder / f"{name}_analysis"), "--no-figures"],
            env=env,
            capture_output=True,
            text=True,
            timeout=timeout,
        )
        same = a.returncode == 0 and bool(table) and metrics_table(a.stdout) == table
    return Flight(
        kind,
        topics,
        mode,
        p.returncode,
        table,
        error,
        row.get("status", "-"),
        int(m.group(1)) if m else 0,
        sum(refused),
        bool(refused) != (kind == "none"),  # without an intruder: nothing refused, nobody named
        (bag.is_dir() and diagnostics_name(bag, f"/{INTRUDER}")) != (kind == "none"),
        same,
        p.stdout + p.stderr,
    )


def _yes(ok: bool) -> str:
    return "yes" if ok else "**no**"


def table_lines(flights: list[Flight]) -> list[str]:
    """The attack table (markdown), one row per flight."""
    head = "| intruder | topics | clock | status | max error after 2 s (m) | exit | sent | refused | named in the output | named in `/diagnostics` |"
    rows = [head + " `hexrotor-analyze`: same table |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for f in flights:
        what = {"none": "none", "valid": "valid-looking", "flood": "malformed flood"}[f.kind]
        topics = {"none": "-", "flood": "every input"}.get(f.kind) or ", ".join(f"`{t}`" for t in f.topics)
        rows.append(
            f"| {what} | {topics} | {f.mode} | {f.status} | {f.error:.4f} | {f.code} | {f.sent} | {f.refused} | {_yes(f.named_in_output)}"
            f" | {_yes(f.named_in_diagnostics)} | {_yes(f.same_table)} |"
        )
    return rows


def replace_table(text: str, rows: list[str]) -> str:
    """``text`` with the lines between the attack table's markers replaced by ``rows``."""
    start, end = f"<!-- {START} -->", f"<!-- {END} -->"
    if start not in text or end not in text:
        raise ValueError(f"no {start} ... {end} markers in the file")
    head, rest = text.split(start, 1)
    _, tail = rest.split(end, 1)
    return head + start + "\n" + "\n".join(rows) + "\n" + end + tail
