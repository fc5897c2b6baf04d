"""launch/hexrotor.launch.py starts what hexrotor-bringup starts: the same nodes, enclaves, parameter files, overrides and remappings.

``launch`` and ``launch_ros`` are not on PyPI: the launch file runs here against stand-ins that
capture its actions' arguments, and is compared with the bringup's ``--ros-args`` for the
same arguments.
"""

import importlib.util
import sys
import types
from pathlib import Path

import pytest
import yaml

pytest.importorskip("rclpy")  # the recorder's overrides name the monitor's topics

from hexrotor_control.tools.bringup.launch_entries import BRINGUP_ONLY  # noqa: E402
from hexrotor_control.tools.bringup.spec import GraphSpec  # noqa: E402

LAUNCH_FILE = Path(__file__).resolve().parents[1] / "launch" / "hexrotor.launch.py"


class _Action:
    def __init__(self, *args, **kwargs):
        self.args, self.kwargs = args, kwargs


class _Context:
    def __init__(self, values):
        self.launch_configurations = dict(values)


@pytest.fixture
def launch_file(monkeypatch):
    """The launch file's module, imported against stand-in ``launch`` / ``launch_ros`` modules."""
    mods = {name: types.ModuleType(name) for name in ("launch", "launch.actions", "launch_ros", "launch_ros.actions")}
    mods["launch"].LaunchDescription = lambda actions: list(actions)
    for name in ("DeclareLaunchArgument", "OpaqueFunction", "Shutdown"):
        setattr(mods["launch.actions"], name, type(name, (_Action,), {}))
    mods["launch_ros.actions"].Node = type("Node", (_Action,), {})
    for name, mod in mods.items():
        monkeypatch.setitem(sys.modules, name, mod)
    spec = importlib.util.spec_from_file_location("hexrotor_launch_file", LAUNCH_FILE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def launched(module, **arguments):
    """The declared arguments' defaults and the Node actions' keyword arguments for ``arguments`` (name:=value)."""
    actions = module.generate_launch_description()
    declared = {a.args[0]: a.kwargs["default_value"] for a in actions if type(a).__name__ == "DeclareLaunchArgument"}
    (opaque,) = [a for a in actions if type(a).__name__ == "OpaqueFunction"]
    nodes = opaque.kwargs["function"](_Context({**declared, **arguments}))
    return declared, [n.kwargs for n in nodes]


def bringup_args(spec, node):
    """What the bringup passes a node: (namespace, enclave, remappings, parameter files, overrides without its own plumbing)."""
    args = spec.ros_args(node)
    assert args[0] == "--ros-args"
    ns, enclave, remaps, files, i = "", "", [], [], 1
    while i < len(args):
        flag, value = args[i], args[i + 1]
        if flag == "-r" and value.startswith("__ns:="):
            ns = value.split(":=", 1)[1]
        elif flag == "-r":
            remaps.append(tuple(value.split(":=", 1)))
        elif flag == "--enclave":
            enclave = value
        else:
            assert flag == "--params-file"
            files.append(value)
        i += 2
    (entry,) = yaml.safe_load(Path(files[-1]).read_text()).values()
    return ns, enclave, remaps, files[:-1], entry["ros__parameters"]


def launch_overrides(kwargs):
    (entry,) = yaml.safe_load(Path(kwargs["parameters"][-1]).read_text()).values()
    return entry["ros__parameters"]


def test_arguments_are_the_bringups_with_its_defaults(launch_file):
    declared, nodes = launched(launch_file)
    assert set(declared) == {"scenario", "position_controller", "attitude_controller", "params", "namespace", "record", "real_time"}
    assert declared["scenario"] == "helix" and declared["params"] == GraphSpec().params  # the bringup's defaults
    assert [n["executable"] for n in nodes] == ["sim_node", "trajectory_node", "position_node", "attitude_node"]
    assert all(n["package"] == "hexrotor_control" for n in nodes)


@pytest.mark.parametrize(
    "arguments",
    [
        {},
        {"params": "tuned", "record": "bags", "namespace": "uav1"},
        {"scenario": "attitude", "attitude_controller": "smc", "params": "paper"},
        {"position_controller": "pid", "attitude_controller": "pid", "real_time": "true"},
    ],
)
def test_same_nodes_parameter_files_and_remappings_as_the_bringup(launch_file, arguments, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _, nodes = launched(launch_file, **arguments)
    real_time = arguments.get("real_time") == "true"
    spec = GraphSpec(  # as hexrotor-bringup builds it from the same arguments
        arguments.get("scenario", "helix"),
        arguments.get("position_controller"),
        arguments.get("attitude_controller"),
        arguments.get("params", "bounded"),
        arguments.get("namespace", ""),
        lockstep=not real_time,
        record=arguments.get("record"),
    )
    assert [n["name"] for n in nodes] == spec.nodes()
    for kw in nodes:
        ns, enclave, remaps, files, overrides = bringup_args(spec, kw["name"])
        assert kw["executable"] == kw["name"]
        assert kw["namespace"] == ns
        # one SROS2 enclave per node, under the namespace (the policy's: hexrotor-bringup --write-policy)
        assert kw["ros_arguments"] == ["--enclave", enclave] and enclave == f"/hexrotor{ns}/{kw['name']}"
        assert [tuple(r) for r in kw["remappings"]] == remaps
        assert kw["parameters"][:-1] == files and len(files) >= 1
        mine = launch_overrides(kw)
        # the bringup's monitor is one more observer the sim and the nodes wait for; the rest is the same
        if "observers" in overrides and kw["name"] != "recorder_node":
            assert mine.pop("observers") == overrides.pop("observers") - 1
        for key in BRINGUP_ONLY:
            overrides.pop(key, None)
        mine.pop("command_line", None), overrides.pop("command_line", None)
        assert mine == overrides, kw["name"]
    assert ("recorder_node" in spec.nodes()) == bool(arguments.get("record"))
    assert [n["name"] for n in nodes if n["on_exit"] is not None] == ["sim_node"]  # the sim's end ends the launch


def test_real_time_places_the_chain_as_the_bringup_does(launch_file):
    _, nodes = launched(launch_file, real_time="true")
    spec = GraphSpec(lockstep=False)
    for kw in nodes:
        cpus, nice = spec.cpus(kw["name"]), spec.niceness(kw["name"])
        prefix = kw["prefix"] or ""
        assert (f"taskset -c {','.join(map(str, sorted(cpus)))}" in prefix) == bool(cpus)
        assert (f"nice -n {nice}" in prefix) == bool(nice)
