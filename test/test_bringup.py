"""hexrotor-bringup as a user runs it: all nodes in one process (the default) or one per node, to the end, and when things go wrong."""

import json
import os
import re
import signal
import time
from pathlib import Path

import pytest

pytest.importorskip("rclpy")

from hexrotor_control.tools.bringup.processes import run_multiprocess  # noqa: E402
from hexrotor_control.tools.bringup.spec import GraphSpec  # noqa: E402

from .processes import alive, wait_for_pids  # noqa: E402


@pytest.mark.slow
def test_readme_main_command_runs_helix_multiprocess(start_bringup, tmp_path):
    from hexrotor_control.tools.analysis.figures import MAIN_JOB_FIGURES

    args = ["--scenario", "helix", "--position-controller", "ta_smrc", "--attitude-controller", "ga_stsmc", "--multi-process", "--record", str(tmp_path)]
    p = start_bringup([*args, "--timing", "--timing-json", str(tmp_path / "timing.json")])
    out, err = p.communicate(timeout=240)
    assert p.returncode == 0, err
    row = next(line for line in out.splitlines() if line.startswith("| helix |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[:4] == ["helix", "ta_smrc", "ga_stsmc", "ok"]
    assert max(float(c) for c in cells[4:7]) < 0.05  # max position error per axis after 2 s
    assert "multi-process, lockstep" in out
    bag = Path(next(line for line in out.splitlines() if line.startswith("bag: ")).split(" ", 1)[1])
    assert bag.parent == tmp_path and (bag / "metadata.yaml").exists()
    assert "MISMATCH" not in out and "| /odometry |" in out
    assert (tmp_path / "figures" / bag.name / "tracking.png").exists() and "figure: " in out  # the plots, from the bag
    assert sorted(f.name for f in (tmp_path / "figures" / bag.name).glob("*.png")) == sorted(MAIN_JOB_FIGURES)  # what the README shows
    # --timing: the phases from the command's start to its exit, in order, the sim's tick 0 and end among them
    timing = json.loads((tmp_path / "timing.json").read_text())
    names = [ph["phase"] for ph in timing["phases"]]
    tick0, flight = names.index("start-up: nodes up, matched, observers ready, tick 0 out"), names.index("flight: tick 0 to the last tick")
    assert names.index("node processes launched") < tick0 < flight
    assert names[-1].startswith("figures") and all(ph["took_s"] >= 0 for ph in timing["phases"])
    assert 0 < timing["first_tick_s"] < timing["total_s"] and timing["sim_s"] == 10.0
    assert timing["start_to_exit_rtf"] == pytest.approx(10.0 / timing["total_s"])
    assert {"sim_node", "trajectory_node", "position_node", "attitude_node", "recorder_node"} <= set(timing["nodes"])
    assert all(0 < n["process"] <= n["created"] <= n["built"] for n in timing["nodes"].values())  # each in its own process, started by the bringup
    assert "timing (wall, s from the command's start):" in out and "start-up to the first tick" in out


@pytest.mark.slow
def test_readme_main_job_flies_the_proposed_pair_composed_by_default(start_bringup, tmp_path):
    """``hexrotor-bringup --params tuned --record DIR``: the helix, TA-SMRC + GA-STSMC, every node in one process, the bag and its figures."""
    from hexrotor_control.tools.analysis.figures import MAIN_JOB_FIGURES

    p = start_bringup(["--params", "tuned", "--record", str(tmp_path)])
    out, err = p.communicate(timeout=240)
    assert p.returncode == 0, err
    row = next(line for line in out.splitlines() if line.startswith("| helix |"))
    assert [c.strip() for c in row.strip("|").split("|")][:4] == ["helix", "ta_smrc", "ga_stsmc", "ok"]
    assert "single process, lockstep" in out and "started sim_node" not in err
    bag = _bag_of(out)
    assert sorted(f.name for f in (tmp_path / "figures" / bag.name).glob("*.png")) == sorted(MAIN_JOB_FIGURES)


def test_one_layout_at_a_time(run_bringup):
    r = run_bringup(["--single-process", "--multi-process"])
    assert r.returncode == 2 and "not allowed with argument" in r.stderr, r.stderr


@pytest.mark.slow
def test_node_dying_stops_the_graph_nonzero(domain_id):
    spec = GraphSpec("helix", parameters={"attitude_node": {"ga_stsmc.gamma1": -1.0}})
    t0 = time.monotonic()
    code, result, _ = run_multiprocess(spec, domain_id, timeout=120)
    assert code != 0 and result is None
    assert time.monotonic() - t0 < 60


@pytest.mark.slow
@pytest.mark.parametrize("how", ["sigint", "sigkill"])
def test_stopping_the_bringup_leaves_no_orphans(start_bringup, how, tmp_path):
    from hexrotor_control.tools.bench.measuring import scenario_file

    # the helix made 300 s long: the signal lands mid-flight (the 10 s helix can be flown and the bringup ending by then)
    p = start_bringup(["--scenario", scenario_file(tmp_path, 300.0), "--multi-process"])
    pids = wait_for_pids(p, 4)
    assert len(pids) == 4
    time.sleep(3.0)  # let the graph get going
    p.send_signal(signal.SIGINT if how == "sigint" else signal.SIGKILL)
    p.communicate(timeout=60)
    assert p.returncode != 0
    end = time.monotonic() + 15
    while any(alive(pid) for pid in pids) and time.monotonic() < end:
        time.sleep(0.1)
    assert not any(alive(pid) for pid in pids)


def test_parameter_overrides_reach_the_node(ros_context):
    from hexrotor_control.graph.nodes.position_node import PositionNode
    from hexrotor_control.tools.bringup.spec import GraphSpec

    # a dotted override must beat the preset's nested value (rcl treats flat dotted keys differently)
    spec = GraphSpec("helix", "smc", params="bounded", parameters={"position_node": {"ta_smrc.singularity_eps": 0.01, "ta_smrc.k": 0.5}})
    node = PositionNode(context=ros_context, cli_args=spec.ros_args("position_node"))
    try:
        assert node.get_parameter("ta_smrc.singularity_eps").value == 0.01
        assert node.get_parameter("ta_smrc.k").value == 0.5
        assert node.get_parameter("controller").value == "smc"
    finally:
        node.destroy_node()


def test_wall_clock_places_the_250_hz_chain_on_a_cpu_of_its_own(monkeypatch):
    """--real-time: sim and attitude node on the first CPU, every other node on the rest; lockstep and --no-pin-cpus leave it to the scheduler."""
    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {3, 1, 2})
    spec = GraphSpec("helix", lockstep=False, record="/tmp/unused")
    place = {n: spec.cpus(n) for n in [*spec.nodes(), "monitor"]}
    assert place["sim_node"] == place["attitude_node"] == {1}
    assert all(place[n] == {2, 3} for n in ("trajectory_node", "position_node", "recorder_node", "monitor"))
    assert all(GraphSpec("helix").cpus(n) is None for n in spec.nodes())  # lockstep
    assert all(GraphSpec("helix", lockstep=False, pin_cpus=False).cpus(n) is None for n in spec.nodes())
    assert spec.awake_cpus() == {1}  # and that CPU is kept out of idle
    assert GraphSpec("helix").awake_cpus() is None
    assert GraphSpec("helix", lockstep=False, pin_cpus=False).awake_cpus() is None
    assert GraphSpec("helix", lockstep=False, keep_awake=False).awake_cpus() is None
    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0})
    assert all(spec.cpus(n) is None for n in spec.nodes())  # one CPU: nothing to separate
    assert spec.awake_cpus() is None


def test_keep_awake_loop_runs_at_idle_priority_and_stops_on_sigint():
    from hexrotor_control.tools.bringup.processes import awake_command, start_process

    p = start_process(awake_command(), dict(os.environ))
    try:
        end = time.monotonic() + 10
        while os.sched_getscheduler(p.pid) != os.SCHED_IDLE and time.monotonic() < end and p.poll() is None:
            time.sleep(0.01)  # the interpreter starting
        assert os.sched_getscheduler(p.pid) == os.SCHED_IDLE
    finally:
        p.send_signal(signal.SIGINT)
        assert p.wait(timeout=10) == 0


@pytest.mark.slow
@pytest.mark.skipif(len(os.sched_getaffinity(0)) < 2, reason="the chain is pinned (and its CPU kept awake) only with two CPUs or more")
def test_real_time_multiprocess_keeps_the_chain_cpu_awake_while_it_flies(domain_id, tmp_path, capfd):
    """--real-time, one process per node: the flight is answered, and the busy loop runs on the chain's CPU only while the graph does."""
    from hexrotor_control.tools.bench.measuring import scenario_file

    spec = GraphSpec(scenario_file(tmp_path, 3.0), "ta_smrc", "ga_stsmc", lockstep=False)
    code, result, _ = run_multiprocess(spec, domain_id, timeout=120)
    err = capfd.readouterr().err
    assert code == 0 and result is not None and result.ok, err
    m = re.search(r"keeping CPU (\d+) out of idle \(pid (\d+)", err)
    assert m and {int(m.group(1))} == spec.awake_cpus(), err
    assert not alive(int(m.group(2)))  # stopped with the graph
    chain, rest = spec.cpus("sim_node"), spec.cpus("position_node")
    for name in ("sim_node", "attitude_node", "trajectory_node", "position_node"):  # placed as GraphSpec.cpus says
        cpus = chain if name in ("sim_node", "attitude_node") else rest
        assert re.search(rf"started {name} \(pid \d+, CPU {','.join(map(str, sorted(cpus)))}\)", err), err
    ticks = int(re.search(r"answered (\d+) of 750 ticks", err).group(1))
    assert ticks >= 0.95 * 750, err
    # the start waits for the observers on the wall clock too: the monitor hears the flight from tick 0
    assert result.series["t"][0] == 0.0 and result.series["t"][-1] == pytest.approx(2.996), err


def test_wall_clock_start_waits_for_the_observers_as_lockstep_does():
    """Every node of a --real-time graph is told the monitor (and the recorder) to match before it answers tick 0."""
    for record in (None, "bags"):
        for lockstep in (True, False):
            spec = GraphSpec("helix", lockstep=lockstep, record=record)
            for name in spec.control_nodes():
                assert spec.overrides(name)["observers"] == 1 + bool(record), (name, lockstep, record)


def test_wall_clock_summary_says_where_the_missing_ticks_went():
    from types import SimpleNamespace

    from hexrotor_control.tools.bringup.report import wall_clock_summary

    period = 4_000_000
    stamps = [k * period for k in range(500, 750) if k != 600]  # the first 2 s unheard, one tick lost later
    mon = SimpleNamespace(ticks=lambda: len(stamps), by_stamp={"command/motor_speed": dict.fromkeys(stamps)})
    line = wall_clock_summary(mon, 750, {"late_commands": 2})
    assert line == (
        "wall clock: the attitude loop answered 249 of 750 ticks "
        "(the sim held the last command for 2 late ones; the monitor heard 249 rotor commands stamped 2.000-2.996 s with 1 gap)"
    )
    mon = SimpleNamespace(ticks=lambda: 750, by_stamp={})
    assert wall_clock_summary(mon, 750, {}) == "wall clock: the attitude loop answered 750 of 750 ticks"


def _bag_of(stdout):
    return Path(next(line for line in stdout.splitlines() if line.startswith("bag: ")).split(" ", 1)[1])


@pytest.mark.slow
@pytest.mark.parametrize("recorder", ["beside", "in the process"])
def test_composition_records_the_multiprocess_bag_and_its_figures(start_bringup, tmp_path, recorder):
    """--single-process --record (every node on one executor, the recorder beside it or in it): the same table, series and PNGs as one process per node."""
    import numpy as np

    from hexrotor_control.tools.analysis.bag_metrics import read_bag
    from hexrotor_control.tools.bench.measuring import scenario_file

    path = scenario_file(tmp_path, 2.0)
    runs = {}
    extra = ["--recorder-in-process"] if recorder == "in the process" else []
    for layout, args in (("multi", ["--multi-process"]), ("single", ["--single-process", *extra])):
        p = start_bringup(["--scenario", path, "--record", str(tmp_path / layout), *args, "--timing"])
        out, err = p.communicate(timeout=300)
        assert p.returncode == 0, err
        # published == recorded, whichever process recorded; a loaded machine can make the lockstep sim resend a tick
        # that went unanswered (its timing's "resends"), so odometry is 500 ticks or a few more, the same in the bag
        odometry = re.search(r"^\| /odometry \| (\d+) \| (\d+) \|$", out, re.M)
        assert "MISMATCH" not in out and odometry and odometry[1] == odometry[2] and 500 <= int(odometry[1]) <= 510
        rows = [line for line in out.splitlines() if line.startswith("| helix_2s |")]
        runs[layout] = (rows, _bag_of(out), out)
    assert runs["single"][0] == runs["multi"][0] and runs["single"][0][0].split("|")[4].strip() == "ok"  # the same metrics table
    assert ("recorder_node: process from" in runs["single"][2]) == (recorder == "beside")  # where the recorder ran (--timing)
    a, b = read_bag(runs["multi"][1]), read_bag(runs["single"][1])
    assert a.series.keys() == b.series.keys() and all(np.array_equal(a.series[k], b.series[k], equal_nan=True) for k in a.series)  # lockstep: same bag
    figs = sorted((runs["single"][1].parent / "figures" / runs["single"][1].name).glob("*.png"))
    assert len(figs) == 5 and all(f.read_bytes() == (runs["multi"][1].parent / "figures" / runs["multi"][1].name / f.name).read_bytes() for f in figs)
