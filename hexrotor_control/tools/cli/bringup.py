"""hexrotor-bringup: start the whole node graph for one scenario, run it to the end, print the metrics.

There is no ``launch`` package off a ROS machine, so this is plain Python::

    hexrotor-bringup --params tuned --record bags/

* the helix with the proposed pair (TA-SMRC + GA-STSMC) by default;
* every node in this process on one executor by default (a component container; with
  ``--record`` the recorder beside it, in a process of its own; ``--executor events|single``),
  or each node in its own process (``--multi-process``: ``python -m
  hexrotor_control.graph.nodes.<node>``, the same modules ``ros2 run hexrotor_control <node>``
  starts);
* lockstep sim time by default, ``--real-time`` for 1x wall clock;
* the scenario runs to its end, then every node is stopped and the bringup exits 0;
  Ctrl-C stops everything; a node that dies makes the bringup stop the others and exit
  non-zero. Children are tied to the bringup (``PR_SET_PDEATHSIG``), so none is orphaned
  even if the bringup itself is killed.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shlex
import signal
import subprocess
import sys
import time
from pathlib import Path

from hexrotor_control.tools.bringup.report import Timeline, describe_exit, refused_publishers, sim_timing, traffic, traffic_error
from hexrotor_control.tools.cli import add_law_arguments

# rclpy, numba's kernels and scipy are imported inside the functions: a recording bringup starts its recorder first
FOXGLOVE_PORT = 8765  # Foxglove's default for a WebSocket connection (foxglove_node's ``port``)


def main(argv: list[str] | None = None) -> int:
    """Entry point ``hexrotor-bringup``."""
    ap = argparse.ArgumentParser(prog="hexrotor-bringup", description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default="helix", help="shipped scenario name, path to a scenario YAML, or a bag (its scenario and parameters flown again)")
    add_law_arguments(ap)
    ap.add_argument("--namespace", default="", help="namespace of every node and topic, e.g. uav1")
    layout = ap.add_mutually_exclusive_group()
    layout.add_argument(
        "--multi-process",
        action="store_true",
        help="each node in a process of its own (default: all nodes in this process, one executor, a component container)",
    )
    layout.add_argument(
        "--single-process",
        action="store_true",
        help="all nodes in this process, one executor (the default, spelled out); with --record the recorder runs beside it, in a process of its own",
    )
    ap.add_argument("--recorder-in-process", action="store_true", help="--record: the recorder in the graph's process too (not with --multi-process)")
    ap.add_argument("--executor", choices=("events", "single"), default="events", help="executor of the one-process graph (not with --multi-process)")
    ap.add_argument("--real-time", action="store_true", help="1x wall clock instead of lockstep")
    ap.add_argument(
        "--no-pin-cpus", action="store_true", help="--real-time: leave every process to the scheduler (default: the 250 Hz chain on a CPU of its own)"
    )
    ap.add_argument(
        "--no-keep-cpu-awake",
        action="store_true",
        help="--real-time: let the 250 Hz chain's CPU idle between ticks (default: a SCHED_IDLE busy loop keeps it awake: tools.bringup.keep_awake)",
    )
    ap.add_argument("--domain-id", type=int, default=int(os.environ.get("ROS_DOMAIN_ID", "0")), help="ROS domain id")
    ap.add_argument("--timeout", type=float, default=600.0, help="give up after this many seconds of wall time")
    ap.add_argument("--no-figures", action="store_true", help="with --record: no figures from the bag")
    ap.add_argument("--failsafe-grace", type=float, default=3.0, help="--multi-process: when a node dies, keep the rest up this long (s) before stopping")
    ap.add_argument("--record", metavar="DIR", help="record a rosbag2 MCAP bag of every topic into DIR")
    ap.add_argument(
        "--foxglove",
        nargs="?",
        type=int,
        const=FOXGLOVE_PORT,
        metavar="PORT",
        help="serve every topic live over the Foxglove WebSocket protocol on PORT (default 8765): open ws://localhost:PORT in Foxglove",
    )
    ap.add_argument("--bag-name", default="", help="name of the bag directory (default: <scenario>_<position>_<attitude>_<time>)")
    ap.add_argument(
        "--write-policy",
        metavar="FILE",
        help="write the graph's SROS2 access-control policy (sros2's policy format, one enclave per node) to FILE and exit, flying nothing",
    )
    ap.add_argument("--keystore", metavar="DIR", help="with --write-policy: also make an SROS2 keystore for it in DIR with openssl (where sros2 is not)")
    ap.add_argument("--timing", action="store_true", help="print where the wall time went, phase by phase, from the command's start to its exit")
    ap.add_argument("--timing-json", metavar="FILE", help="write those phases as JSON to FILE (hexrotor-bench)")
    ap.add_argument("--stats-json", metavar="FILE", help="write every node's counts (published; the recorder's received, written, lost) as JSON to FILE")
    a = ap.parse_args(argv)
    signal.signal(signal.SIGINT, signal.default_int_handler)  # stopped by SIGINT as ros2 launch is, even if a shell started it with SIGINT ignored
    timeline = Timeline()
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    workers = None
    if a.record and not a.no_figures:
        from hexrotor_control.tools.bringup.figure_workers import FigureWorkers

        workers = FigureWorkers(start=a.multi_process)  # they import while the graph flies (one process: from its first tick)
    standby = None
    if a.record and not a.multi_process and not a.recorder_in_process:
        from hexrotor_control.tools.bringup.processes import standby_recorder

        standby = standby_recorder(a.domain_id)  # it imports while this process does
    try:
        return _bringup(a, argv, timeline, workers, standby)
    finally:
        if workers is not None:
            workers.close()
        if standby is not None and standby.poll() is None and standby.stdin is not None and not standby.stdin.closed:
            standby.kill()  # never given its arguments (the bringup stopped before the graph): nothing recorded
            standby.wait()


def _bringup(a: argparse.Namespace, argv: list[str] | None, timeline: Timeline, workers, standby=None) -> int:  # noqa: ANN001
    from hexrotor_control.graph.bag import BagError, check_output
    from hexrotor_control.runner.run import format_table
    from hexrotor_control.tools.bringup.composed import run_single_process
    from hexrotor_control.tools.bringup.processes import run_multiprocess
    from hexrotor_control.tools.bringup.spec import GraphSpec
    from hexrotor_control.tools.run_config import resolve_run
    from hexrotor_sim.scenarios.schema import ScenarioError

    try:
        run = resolve_run(a.scenario, a.params, a.position_controller, a.attitude_controller)
        if a.record and not a.write_policy:
            check_output(Path(a.record), 50 * 2**20)
    except (ScenarioError, OSError, BagError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    spec = GraphSpec.from_run(
        run,
        a.namespace,
        lockstep=not a.real_time,
        record=a.record,
        pin_cpus=not a.no_pin_cpus,
        keep_awake=not a.no_keep_cpu_awake,
        command_line=shlex.join(["hexrotor-bringup", *(sys.argv[1:] if argv is None else argv)]),
        foxglove=a.foxglove,
    )
    if a.write_policy:
        return _write_policy(spec, a)
    if a.record:
        law = f"{run.position_law}_{run.attitude_law}"
        spec.bag_name = a.bag_name or f"{Path(run.scenario_source).stem}_{law}_{time.strftime('%Y%m%d_%H%M%S')}".replace("-_", "")
    timeline.mark("interpreter, imports, arguments, scenario and parameters")
    t0 = time.monotonic()
    reap: list[subprocess.Popen] = []  # the recorder's process, its bag complete, exiting while the figures are drawn
    try:
        if not a.multi_process:
            figures = workers.start if workers is not None else None  # the figure workers start once the first tick is out
            code, result, stats = run_single_process(spec, a.domain_id, a.executor, a.timeout, timeline, not a.recorder_in_process, standby, reap, figures)
        else:
            code, result, stats = run_multiprocess(spec, a.domain_id, a.timeout, a.failsafe_grace, timeline)
    except RuntimeError as exc:  # rclpy's RCLError: this process's context or node refused (e.g. secure mode without its plugins)
        if not str(exc).startswith(("error creating node", "failed to initialize rcl")):
            raise
        secure = os.environ.get("ROS_SECURITY_ENABLE", "").lower() == "true"
        print(f"error: {exc}" + ("\n(ROS_SECURITY_ENABLE=true: docs/ros.md, secure mode)" if secure else ""), file=sys.stderr)
        return 2
    wall = time.monotonic() - t0
    sim_s = 0.0
    if result is not None:
        print(format_table([result]))
        rate = run.loops.attitude_rate
        sim_s = result.series["t"][-1] + 1.0 / rate if len(result.series["t"]) else 0.0
        mode = "multi-process" if a.multi_process else "single process"
        flight = sim_timing(stats).get("wall_s", math.nan)  # the sim's own: tick 0 out to the last tick
        kind = f"{mode}, {'wall clock' if a.real_time else 'lockstep'}"
        if flight > 0:
            rate = f"{sim_s:.2f} s simulated in {flight:.2f} s of flight ({sim_s / flight:.2f}x real time)"
            print(f"{kind}: {rate}; {wall:.1f} s in all, start-up and shutdown included")
        else:
            print(f"{kind}: {sim_s:.2f} s simulated in {wall:.2f} s wall, start-up and shutdown included ({sim_s / wall:.2f}x real time)")
        if not result.ok:
            print(f"error: {result.status}", file=sys.stderr)
            code = code or 1
    intruders = refused_publishers(stats)
    if intruders:  # the graph's nodes took nothing from them (docs/reliability.md)
        print("\npublishers outside the graph, refused by its nodes:\n" + "\n".join(intruders))
    if a.stats_json:
        Path(a.stats_json).write_text(json.dumps(stats, indent=1) + "\n", encoding="utf-8")
    table, same, bag = traffic(stats)
    if bag and code != 0 and not result:
        print(f"\nbag (what was published until the graph stopped): {bag}")
    elif bag:
        print("\nmessages per topic, published and recorded:\n" + table)
        print(f"\nbag: {bag}")
        if not same:
            print(traffic_error(stats), file=sys.stderr)
            code = code or 1
    timeline.mark("metrics table, messages per topic")
    if bag and workers is not None and code == 0:
        from hexrotor_control.tools.analysis.figures import MAIN_JOB_FIGURES

        out = Path(a.record) / "figures" / Path(bag).name
        # the plots come from the bag, as a user's own analysis would (hexrotor-analyze draws the same PNGs, and more)
        try:
            for f in workers.draw(Path(bag), a.namespace, out, MAIN_JOB_FIGURES):
                print(f"figure: {f}")
        except RuntimeError as exc:
            print(f"error: figures: {exc}", file=sys.stderr)
            code = code or 1
        timeline.mark(f"figures ({len(MAIN_JOB_FIGURES)}, {workers.n} worker processes, from the bag)")
    if reap:
        from hexrotor_control.tools.bringup.processes import stop
        from hexrotor_control.tools.bringup.spec import RECORDER_STOP_GRACE

        stop({str(p.pid): p for p in reap}, grace=RECORDER_STOP_GRACE, signal_first=False)
        for p in (p for p in reap if p.returncode != 0):
            print(f"error: recorder_node (pid {p.pid}) {describe_exit(p.returncode)} after finishing the bag", file=sys.stderr)
            code = code or 1
    if a.timing or a.timing_json:
        text, doc = timeline.report(stats, sim_s)
        if a.timing:
            print("\ntiming (wall, s from the command's start):\n" + text)
        if a.timing_json:
            doc["mode"] = "multi-process" if a.multi_process else "single process"
            Path(a.timing_json).write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    return code


def _write_policy(spec, a: argparse.Namespace) -> int:  # noqa: ANN001
    """``--write-policy FILE`` (and ``--keystore DIR``): the policy of the graph this command would start, and its keystore."""
    from hexrotor_control.tools.bringup.security_policy import MONITOR, policy_xml
    from hexrotor_control.tools.bringup.spec import RECORDER

    composed = tuple(n for n in [*spec.nodes(), MONITOR] if a.recorder_in_process or n != RECORDER)
    path = Path(a.write_policy)
    path.write_text(policy_xml(spec, composed), encoding="utf-8")
    print(f"policy: {path}")
    if a.keystore:
        from hexrotor_control.tools.bringup.keystore import KeystoreError, generate_artifacts

        try:
            names = generate_artifacts(Path(a.keystore), path, a.domain_id)
        except KeystoreError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        print(f"keystore: {a.keystore} (enclaves {', '.join(names)}, domain {a.domain_id})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
