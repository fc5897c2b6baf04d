"""Shared fixtures: isolated ROS graphs (own Context, own domain id, localhost discovery)."""

import itertools
import os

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
