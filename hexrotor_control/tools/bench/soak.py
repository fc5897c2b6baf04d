"""The recording soak (section i of ``hexrotor-bench``, ``--soak N``): recorded lockstep flights in every layout, under load.

Each round flies the same short helix :data:`AT_ONCE` times in every layout of
:data:`SOAK_LAYOUTS`, all at once, each on a ROS domain of its own (the others are the
"other graphs"), while :data:`BURNERS` CPU-bound processes run beside them for the whole
soak: a load like a test suite's on a small machine. Per flight: the bringup's own counts
(``--stats-json``: published per topic, received by the recorder, written to the bag,
losses the middleware reported), and a digest of the bag's series (lockstep: every flight of
the scenario must give the same one).
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np

#: The layouts a flight is recorded in: one process per node; the composition with the recorder beside it; with it inside
SOAK_LAYOUTS: dict[str, tuple[str, ...]] = {
    "one process per node": ("--multi-process",),
    "one process, recorder beside it": ("--single-process",),
    "one process, recorder in it": ("--single-process", "--recorder-in-process"),
}
#: Flights of each layout flown at once in a round (each on a domain of its own)
AT_ONCE = 2
#: CPU-bound neighbour processes for the whole soak (the machine's cores, at least two)
BURNERS = max(2, os.cpu_count() or 2)
#: The scenario flown: the helix made this long (s), as the bringup test flies it
SOAK_DURATION = 2.0
_BURN = "while True: pass"


@contextmanager
def cpu_load(n: int) -> Iterator[list[subprocess.Popen]]:
    """``n`` CPU-bound processes (a busy loop each) for as long as the block runs."""
    procs = [subprocess.Popen([sys.executable, "-c", _BURN]) for _ in range(n)]
    try:
        yield procs
    finally:
        for p in procs:
            p.kill()
            p.wait()


def soak_command(layout: str, scenario: str, record: Path, domain: int, stats: Path) -> list[str]:
    """The bringup of one soak flight in ``layout``: recorded into ``record``, no figures, its counts to ``stats``."""
    head = [sys.executable, "-m", "hexrotor_control.tools.cli.bringup"]
    where = ["--record", str(record), "--domain-id", str(domain), "--no-figures", "--stats-json", str(stats)]
    return [*head, "--scenario", scenario, *SOAK_LAYOUTS[layout], *where]


def series_digest(bag: Path) -> str:
    """SHA-256 of a bag's per-tick samples: every stamp and its values (:func:`~hexrotor_control.graph.series.sample_values`), topic by topic.

    In file order, the first of a re-sent stamp kept (as the analysis reads a bag): lockstep
    flights of one scenario give the same digest however their messages were timed.
    """
    from hexrotor_control.graph.bag_read import raw_messages
    from hexrotor_control.graph.series import BYTES_TOPICS, sample_values

    wanted = {f"/{t}": t for t in BYTES_TOPICS}
    by_stamp: dict[str, dict[int, bytes]] = {t: {} for t in wanted}
    for mcap in sorted(Path(bag).glob("*.mcap")):
        for _schema, channel, data in raw_messages(mcap, set(wanted)):
            ns, values = sample_values(wanted[channel.topic], data)
            by_stamp[channel.topic].setdefault(ns, np.asarray(values, dtype=float).tobytes())
    h = hashlib.sha256()
    for topic in sorted(by_stamp):
        h.update(topic.encode())
        for ns in sorted(by_stamp[topic]):
            h.update(ns.to_bytes(8, "little", signed=True) + by_stamp[topic][ns])
    return h.hexdigest()


def bag_stamps(bag: Path, topic: str) -> list[int]:
    """The stamps (ns) of ``topic``'s messages in ``bag``, in file order: every recorded type starts with its stamp (a header or a time)."""
    from hexrotor_control.graph.bag_read import raw_messages

    mcap = next(Path(bag).glob("*.mcap"))
    out = []
    for _schema, _channel, data in raw_messages(mcap, {topic}):
        sec, nsec = np.frombuffer(data[4:12], dtype="<i4,<u4")[0]
        out.append(int(sec) * 1_000_000_000 + int(nsec))
    return out


def flight_counts(stats: list[dict]) -> dict[str, dict[str, int]]:
    """Per topic (the recorder's ``/tf`` left out): published (every node's sum), received by the recorder, written, lost by the middleware."""
    published: dict[str, int] = {}
    rec: dict = {}
    for st in stats:
        for topic, n in st.get("published", {}).items():
            published[topic] = published.get(topic, 0) + n
        if "recorded" in st:
            rec = st
    topics = sorted((set(published) | set(rec.get("recorded", {}))) - {"/tf"})
    keys = (("received", "recorded"), ("written", "written"), ("lost", "lost"))
    return {t: {"published": published.get(t, 0), **{k: rec.get(src, {}).get(t, 0) for k, src in keys}} for t in topics}


def fly(layout: str, scenario: str, folder: Path, domain: int) -> subprocess.Popen:
    """Start one soak flight (its bag, counts and output in ``folder``, emptied first: a flight cut off by a stopped soak is flown again)."""
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE=os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST"))
    out = open(folder / "output.txt", "w", encoding="utf-8")  # noqa: SIM115 - closed with the process (collect)
    return subprocess.Popen(soak_command(layout, scenario, folder / "bags", domain, folder / "stats.json"), stdout=out, stderr=subprocess.STDOUT, env=env)


def collect(layout: str, proc: subprocess.Popen, folder: Path, timeout: float, keep: bool) -> dict:
    """One flight's result: exit code, counts per topic, the series digest, and for a topic the bag lacks, the stamps it lacks."""
    try:
        rc = proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        rc = proc.wait()
    stats_file = folder / "stats.json"
    stats = json.loads(stats_file.read_text(encoding="utf-8")) if stats_file.exists() else []
    counts = flight_counts(stats)
    bags = sorted((folder / "bags").glob("*/metadata.yaml"))
    bag = bags[0].parent if bags else None
    doc: dict = {"layout": layout, "code": rc, "counts": counts, "digest": None, "missing": {}}
    if bag is not None:
        try:
            doc["digest"] = series_digest(bag)
        except Exception as exc:  # noqa: BLE001 - an unreadable bag is a failed flight, reported
            doc["digest"] = f"unreadable: {exc}"
        for topic, c in counts.items():
            if c["written"] != c["published"]:
                stamps = bag_stamps(bag, topic)
                doc["missing"][topic] = {"stamps": len(stamps), "first": stamps[:3], "last": stamps[-3:]}
    doc["loss"] = rc != 0 or not counts or any(c["published"] != c["written"] or c["received"] != c["written"] for c in counts.values())
    if doc["loss"]:
        doc["output"] = (folder / "output.txt").read_text(encoding="utf-8")[-3000:]
    if not (keep or doc["loss"]):
        shutil.rmtree(folder, ignore_errors=True)
    return doc


def read_log(log: Path | None) -> list[dict]:
    """The flights of an earlier soak's log (JSON lines), [] without one."""
    if log is None or not log.exists():
        return []
    return [json.loads(line) for line in log.read_text(encoding="utf-8").splitlines() if line.strip()]


def soak(flights: int, domain: int, folder: Path, log: Path | None = None, keep: bool = False, at_once: int = AT_ONCE) -> dict:
    """``flights`` recorded flights in each layout, ``at_once`` per layout at a time (all layouts together), beside :data:`BURNERS` busy loops.

    A round flies ``at_once * len(SOAK_LAYOUTS)`` graphs at once, each on a domain of its own
    from ``domain`` on. Every flight's result goes to ``log`` (JSON lines) as it comes, and the
    rounds a log holds already are not flown again (a soak stopped half-way goes on from
    there). A flight with a loss keeps its folder in ``folder`` (its bag and output).
    """
    from hexrotor_control.tools.bench.measuring import scenario_file

    scenario = scenario_file(folder, SOAK_DURATION)
    rounds = -(-flights // at_once)
    done = {(d["round"], d["slot"], d["layout"]): d for d in read_log(log)}
    t0 = time.monotonic()
    with cpu_load(BURNERS):
        for r in range(rounds):
            slots = [(j, i, layout) for j in range(at_once) for i, layout in enumerate(SOAK_LAYOUTS) if (r, j, layout) not in done]
            where = {(j, layout): folder / f"r{r:03d}_{j}_{i}" for j, i, layout in slots}
            started = {(j, layout): fly(layout, scenario, where[j, layout], domain + j * len(SOAK_LAYOUTS) + i) for j, i, layout in slots}
            for (j, layout), proc in started.items():
                doc = collect(layout, proc, where[j, layout], 900.0, keep)
                doc.update(round=r, slot=j)
                done[r, j, layout] = doc
                if log is not None:
                    with open(log, "a", encoding="utf-8") as f:
                        f.write(json.dumps(doc) + "\n")
            if started:
                lost = sum(d["loss"] for d in done.values())
                print(f"  round {r + 1}/{rounds}: {len(done)} flights, {lost} with a loss, {time.monotonic() - t0:.0f} s", flush=True)
    return soak_summary(sorted(done.values(), key=lambda d: (d["round"], d["slot"])))


def soak_summary(flights: list[dict]) -> dict:
    """Per layout: flights, flights with any loss, messages published and recorded, distinct series digests; and over all."""
    per: dict[str, dict] = {}
    for d in flights:
        s = per.setdefault(d["layout"], {"flights": 0, "with_loss": 0, "published": 0, "written": 0, "lost_events": 0, "failed": 0, "digests": {}})
        s["flights"] += 1
        s["with_loss"] += bool(d["loss"])
        s["failed"] += d["code"] != 0
        s["published"] += sum(c["published"] for c in d["counts"].values())
        s["written"] += sum(min(c["written"], c["published"]) for c in d["counts"].values())
        s["lost_events"] += sum(c["lost"] for c in d["counts"].values())
        s["digests"][str(d["digest"])] = s["digests"].get(str(d["digest"]), 0) + 1
    every = {dg for s in per.values() for dg in s["digests"]}
    at_once = max((sum(1 for e in flights if (e["round"], e["layout"]) == (d["round"], d["layout"])) for d in flights), default=0)
    return {"at_once": at_once, "burners": BURNERS, "duration": SOAK_DURATION, "layouts": per, "digests": sorted(every), "flights": flights}


def soak_section(m: dict) -> list[str]:
    """The report's section i: the recording soak's table, per layout, and whether every lockstep bag was the same."""
    per = m["layouts"]
    n = min((s["flights"] for s in per.values()), default=0)
    graphs = m["at_once"] * len(per)
    lines = [
        SOAK_HEADING,
        "",
        f"Generated by `hexrotor-bench --soak {n} --soak-log FILE --out docs/performance.md` ({m.get('date', '-')}, the flights in FILE); "
        "every figure below is its output.",
        "",
        f"{n} recorded flights in each layout: the {m['duration']:g} s helix (TA-SMRC + GA-STSMC, lockstep), up to {m['at_once']} flights of every layout "
        f"at a time (up to {graphs} graphs at once, each on a ROS domain of its own), beside {m['burners']} CPU-bound processes (a busy loop each) for "
        "the whole soak, on a machine other jobs were using too. Published is every node's own count; recorded is what the bag holds of it (its "
        "per-topic message counts; the recorder's `/tf` left out); a flight with a loss is one whose bag lacks a published message or whose "
        "bringup failed. Lost by the middleware: the recorder's subscriptions' messages-lost events. The bag's series: every per-tick sample's stamp "
        "and values, topic by topic, digested; lockstep makes them the same for every flight of the scenario, in every layout.",
        "",
        "| layout | flights | with any loss | messages published | recorded | lost by the middleware | bag series |",
        "|---|---|---|---|---|---|---|",
    ]
    first = m["digests"][0] if m["digests"] else None
    for layout, s in per.items():
        share = s["written"] / s["published"] if s["published"] else float("nan")
        same = "all identical" if set(s["digests"]) == {first} else f"{len(s['digests'])} different"
        lines.append(f"| {layout} | {s['flights']} | {s['with_loss']} | {s['published']:,} | {s['written']:,} ({share:.4%}) | {s['lost_events']} | {same} |")
    verdict = "one and the same in every flight of every layout" if len(m["digests"]) == 1 else f"{len(m['digests'])} different ones"
    lines += ["", f"The bags' series: {verdict}."]
    return lines


#: The heading of section i in ``docs/performance.md``
SOAK_HEADING = "## i. Recording soak under load"


def section_of(text: str, heading: str) -> list[str]:
    """The lines of the section under ``heading`` in ``text`` (up to the next heading), [] when it has none."""
    lines = text.splitlines()
    if heading not in lines:
        return []
    at = lines.index(heading)
    end = next((i for i in range(at + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
    return lines[at:end]


def with_section(text: str, heading: str, section: list[str], before: str) -> str:
    """``text`` (a report) with the section under ``heading`` replaced by ``section``, or put in before the heading ``before`` (else at the end)."""
    lines = text.splitlines()
    if heading in lines:
        at = lines.index(heading)
        end = next((i for i in range(at + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
        lines[at:end] = [*section, ""]
    else:
        at = next((i for i, line in enumerate(lines) if line.startswith(before)), len(lines))
        lines[at:at] = [*section, ""]
    return "\n".join(lines) + "\n"
