"""The process fixtures: a test's processes run on its domain, and nothing they started outlives the test."""

import os
import subprocess
import sys
import time

import pytest

from .processes import alive

#: A process that starts a child of its own, prints its pid, and waits
PARENT = """
import subprocess, sys, time
child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(600)"])
print(child.pid, flush=True)
time.sleep(600)
"""


def _group_alive(pgid):
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    return True


def _gone(pids, timeout=10):
    end = time.monotonic() + timeout
    while any(alive(pid) for pid in pids) and time.monotonic() < end:
        time.sleep(0.05)
    return not any(alive(pid) for pid in pids)


def test_close_kills_a_process_and_what_it_started(processes):
    procs = processes  # closed here, and again (nothing left) after the test
    p = procs.start([sys.executable, "-c", PARENT])
    child = int(p.stdout.readline())
    assert alive(p.pid) and alive(child)
    procs.close()
    assert _gone([p.pid, child])


def test_close_kills_what_an_ended_process_left_behind(processes):
    procs = processes
    p = procs.start([sys.executable, "-c", "import subprocess, sys; print(subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(600)']).pid)"])
    child = int(p.stdout.readline())
    assert p.wait(timeout=30) == 0 and alive(child)  # an orphan
    procs.close()
    assert _gone([child])


def test_a_run_past_its_timeout_is_killed_with_its_group(processes):
    with pytest.raises(subprocess.TimeoutExpired):
        processes.run([sys.executable, "-c", PARENT], timeout=2)
    (p,) = processes._started
    end = time.monotonic() + 10
    while _group_alive(p.pid) and time.monotonic() < end:  # its child, reparented, is reaped by init
        time.sleep(0.05)
    assert p.poll() is not None and not _group_alive(p.pid)


def test_the_environment_names_the_domain_and_localhost(processes, domain_id):
    r = processes.run([sys.executable, "-c", "import os; print(os.environ['ROS_DOMAIN_ID'], os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'])"])
    assert r.returncode == 0 and r.stdout.split() == [str(domain_id), "LOCALHOST"]
