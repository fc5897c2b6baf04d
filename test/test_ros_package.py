"""The package as ROS users get it: colcon build, ros2-run style resolution, parameters, SIGINT."""

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("rclpy")

ROOT = Path(__file__).resolve().parents[1]
COLCON = Path(sys.executable).parent / "colcon"


@pytest.fixture(scope="module")
def workspace(tmp_path_factory):
    if not COLCON.exists():
        pytest.skip("colcon is not installed (requirements-dev.txt)")
    ws = tmp_path_factory.mktemp("ws")
    src = ws / "src" / "hexrotor_control"
    ignore = shutil.ignore_patterns(".git", ".venv", "build", "install", "log", "runs", "bags", "__pycache__", "*.egg-info", ".pytest_cache", ".ruff_cache")
    shutil.copytree(ROOT, src, ignore=ignore)
    listing = subprocess.run([str(COLCON), "list"], cwd=ws, capture_output=True, text=True, check=True).stdout
    assert "hexrotor_control\tsrc/hexrotor_control\t(ros.ament_python)" in listing
    subprocess.run([str(COLCON), "build"], cwd=ws, capture_output=True, text=True, check=True)
    return ws


def ros_env(ws, domain_id):
    prefix = ws / "install" / "hexrotor_control"
    site = next(prefix.glob("lib/python3*/site-packages"))
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    env["AMENT_PREFIX_PATH"] = os.pathsep.join([str(prefix), env.get("AMENT_PREFIX_PATH", "")]).rstrip(os.pathsep)
    env["PYTHONPATH"] = os.pathsep.join([str(site), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    return env


def ros2_run_path(env, package, executable):
    """What `ros2 run` does: the package prefix from the ament index, then lib/<package>/<exe>."""
    code = f"from ament_index_python.packages import get_package_prefix; print(get_package_prefix({package!r}))"
    prefix = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout.strip()
    return Path(prefix) / "lib" / package / executable


@pytest.mark.slow
def test_colcon_install_layout(workspace):
    prefix = workspace / "install" / "hexrotor_control"
    for exe in ("sim_node", "trajectory_node", "position_node", "attitude_node"):
        assert (prefix / "lib" / "hexrotor_control" / exe).is_file()
    assert (prefix / "share" / "ament_index" / "resource_index" / "packages" / "hexrotor_control").is_file()
    assert (prefix / "share" / "hexrotor_control" / "package.xml").is_file()
    assert (prefix / "share" / "hexrotor_control" / "config" / "paper.yaml").is_file()
    assert (prefix / "share" / "hexrotor_control" / "launch" / "hexrotor.launch.py").is_file()  # ros2 launch hexrotor_control hexrotor.launch.py


@pytest.mark.slow
def test_ros2_run_position_node_advertises_and_stops_on_sigint(workspace, ros_context, domain_id, processes):
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node

    env = ros_env(workspace, domain_id)
    exe = ros2_run_path(env, "hexrotor_control", "position_node")
    assert exe.is_file()
    proc = processes.start([str(exe), "--ros-args", "-p", "use_sim_time:=true"], env=env)
    probe = Node("probe", context=ros_context)
    ex = SingleThreadedExecutor(context=ros_context)
    ex.add_node(probe)
    try:
        pubs, subs = set(), set()
        want_pubs, want_subs = {"/command/attitude", "/command/thrust", "/debug/position/force"}, {"/odometry", "/command/trajectory"}
        end = time.monotonic() + 30
        while time.monotonic() < end and not (want_pubs <= pubs and want_subs <= subs):  # discovery brings the topics in one by one
            ex.spin_once(timeout_sec=0.1)
            if ("position_node", "/") in [(n, ns) for n, ns in probe.get_node_names_and_namespaces()]:
                pubs = {t for t, _ in probe.get_publisher_names_and_types_by_node("position_node", "/")}
                subs = {t for t, _ in probe.get_subscriber_names_and_types_by_node("position_node", "/")}
        assert want_pubs <= pubs, pubs
        assert want_subs <= subs, subs
        assert proc.poll() is None
    finally:
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=20)
        ex.shutdown()
        probe.destroy_node()
    assert proc.returncode == 0, err


@pytest.mark.parametrize(
    "node, override, name",
    [
        ("position_node", "ta_smrc.a:=[-1.0, 3.0, 2.0]", "ta_smrc.a"),
        ("position_node", "position_rate:=0.0", "position_rate"),
        ("attitude_node", "ga_stsmc.gamma1:=-4.0", "ga_stsmc.gamma1"),
        ("attitude_node", "controller:=lqr", "controller"),
        ("sim_node", "plant_dt:=0.5", "plant_dt"),
        ("sim_node", "scenario:=no_such_scenario", "scenario"),
    ],
)
def test_bad_parameter_exits_nonzero_naming_it(node, override, name, run_node):
    r = run_node(node, ["--ros-args", "-p", override])
    assert r.returncode != 0
    assert name in r.stderr, r.stderr
