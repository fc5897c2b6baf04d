"""Shared fixtures: isolated ROS graphs (own Context, own domain id, localhost discovery), the processes a test starts; the `ray` tests left out by default."""

import itertools
import os
import re

import pytest

from .processes import Processes

os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
# one domain id per test graph; the base moves with the process id so two suites on one
# machine do not meet (Fast DDS allows ids 0-232 with its default port mapping)
# HEXROTOR_TEST_DOMAIN_BASE pins the ids to [base, base + 30) instead (reused in turn), for
# several suites run side by side on one machine on purpose
if "HEXROTOR_TEST_DOMAIN_BASE" in os.environ:
    _base = int(os.environ["HEXROTOR_TEST_DOMAIN_BASE"])
    _domains = (_base + i % 30 for i in itertools.count())
else:
    _domains = itertools.count(10 + (os.getpid() % 9) * 20)


@pytest.fixture
def domain_id():
    return next(_domains)


@pytest.fixture(scope="module")
def module_domain_id():
    """A domain id for a module-scoped graph (one flight several tests read)."""
    return next(_domains)


@pytest.fixture
def ros_context(domain_id):
    rclpy = pytest.importorskip("rclpy")
    from rclpy.context import Context

    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    yield ctx
    rclpy.shutdown(context=ctx)


@pytest.fixture
def processes(domain_id):
    """Start processes on the test's domain (test/processes.py); when the test ends, each is killed with its process group."""
    procs = Processes(domain_id)
    yield procs
    procs.close()


@pytest.fixture
def start_bringup(processes):
    """``start_bringup(args)``: the bringup started on the test's domain, a Popen with stdout and stderr piped."""
    return processes.start_bringup


@pytest.fixture
def run_bringup(processes):
    """``run_bringup(args, timeout=60)``: the bringup run to its end on the test's domain, a CompletedProcess."""
    return processes.run_bringup


@pytest.fixture
def run_node(processes):
    """``run_node(node, args, timeout=60, input=None)``: ``python -m hexrotor_control.graph.nodes.NODE ARGS`` run to its end."""
    return processes.run_node


def pytest_collection_modifyitems(config, items):
    """Leave the `ray` and `attack` tests out unless ``-m`` names them: an addopts ``-m`` would be replaced by the user's (``-m "not slow"``)."""
    expr = config.getoption("markexpr", "") or ""
    for marker in ("ray", "attack"):
        if re.search(rf"\b{marker}\b", expr):
            continue
        out = [item for item in items if item.get_closest_marker(marker)]
        if out:
            config.hook.pytest_deselected(items=out)
            items[:] = [item for item in items if not item.get_closest_marker(marker)]
