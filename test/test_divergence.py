"""A vehicle carried away from its reference ends ``diverged``, in the runner's words, in the graph and the bringup alike."""


import pytest
import yaml

from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.runner.run import simulate
from hexrotor_sim.scenarios.schema import load

pytestmark = pytest.mark.slow  # each test flies through the node graph

#: A constant lateral push no tilt limit can hold: the vehicle is 50 m off in about a second.
PUSHED = {
    "name": "pushed",
    "description": "hover at the origin under a 100 m/s^2 lateral push",
    "duration": 2.0,
    "reference": {"kind": "position", "position": [0, 0, 0], "yaw": 0},
    "disturbance": {"acceleration": [100.0, 0, 0]},
}
PERIOD = 1.0 / 250.0  # the attitude tick


@pytest.fixture
def pushed(tmp_path):
    path = tmp_path / "pushed.yaml"
    path.write_text(yaml.safe_dump(PUSHED), encoding="utf-8")
    return str(path)


def test_graph_and_runner_end_a_carried_away_flight_alike(ros_context, pushed):
    pytest.importorskip("rclpy")
    from hexrotor_control.tools.bringup.composed import InProcessGraph
    from hexrotor_control.tools.bringup.monitoring import score
    from hexrotor_control.tools.bringup.spec import GraphSpec

    runner = simulate(load(pushed), LoopConfig.from_file("bounded", "ta_smrc", "ga_stsmc"))
    assert runner.status.startswith("diverged at t=") and runner.status.endswith(": position error above 50.0 m"), runner.status
    spec = GraphSpec(pushed, "ta_smrc", "ga_stsmc", "bounded")
    graph = InProcessGraph([spec], ros_context, "single")
    try:
        graph.spin_until_done(timeout=300)
        sim = graph.sims[0]
        assert sim.finished and sim.failure == runner.status
        graph_t = score(graph.monitors[0], spec).series["t"]
    finally:
        graph.close()
    assert abs(graph_t[-1] - runner.series["t"][-1]) <= PERIOD + 1e-9, (graph_t[-1], runner.series["t"][-1])
    assert graph_t[-1] < PUSHED["duration"] - 0.5  # it ended there, not at the scenario's end


@pytest.mark.parametrize("layout", ["--single-process", "--multi-process"])
def test_bringup_exits_nonzero_and_never_calls_it_ok(run_bringup, pushed, layout):
    p = run_bringup(["--scenario", pushed, "--params", "bounded", layout], timeout=600)
    assert p.returncode != 0, p.stdout + p.stderr
    assert "diverged at t=" in p.stderr and "position error above 50.0 m" in p.stderr, p.stderr
    rows = [line for line in p.stdout.splitlines() if line.startswith("|") and "pushed" in line]
    assert all("| ok |" not in r and " ok " not in r for r in rows), p.stdout


def test_the_runner_command_exits_nonzero_and_never_calls_it_ok(pushed, capsys):
    from hexrotor_control.tools.cli.run import main

    assert main(["--scenario", pushed, "--params", "bounded"]) == 1
    out = capsys.readouterr()
    assert "diverged at t=" in out.err and "position error above 50.0 m" in out.err, out.err
    rows = [line for line in out.out.splitlines() if line.startswith("| pushed")]
    assert rows and all("| ok |" not in r for r in rows), out.out
