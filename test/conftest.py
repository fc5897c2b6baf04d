"""Shared fixtures: isolated ROS graphs (own Context, own domain id, localhost discovery); the `ray` tests left out by default."""

import itertools
import os
import re

import pytest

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


@pytest.fixture
def ros_context(domain_id):
    rclpy = pytest.importorskip("rclpy")
    from rclpy.context import Context

    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    yield ctx
    rclpy.shutdown(context=ctx)


def pytest_collection_modifyitems(config, items):
    """Leave the `ray` tests out unless ``-m`` names them: an addopts ``-m`` would be replaced by the user's (``-m "not slow"``)."""
    if re.search(r"\bray\b", config.getoption("markexpr", "") or ""):
        return
    ray = [item for item in items if item.get_closest_marker("ray")]
    if ray:
        config.hook.pytest_deselected(items=ray)
        items[:] = [item for item in items if not item.get_closest_marker("ray")]
