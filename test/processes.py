"""Processes a test starts (the bringup, a node, a probe): on its own ROS domain, localhost discovery, no orphans.

The fixtures ``processes``, ``start_bringup``, ``run_bringup`` and ``run_node`` (conftest.py) hand these out.
"""

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

BRINGUP = "hexrotor_control.tools.cli.bringup"
NODES = "hexrotor_control.graph.nodes"


def alive(pid):
    """Whether process ``pid`` still runs (a zombie does not)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().split()[2] != "Z"
    except FileNotFoundError:
        return False


def wait_for_pids(proc, n, timeout=60):
    """Read stderr until n 'started ... (pid N)' lines are seen."""
    pids, end = [], time.monotonic() + timeout
    while len(pids) < n and time.monotonic() < end:
        line = proc.stderr.readline()
        m = re.search(r"started \w+ \(pid (\d+)", line)
        if m:
            pids.append(int(m.group(1)))
    return pids


class Processes:
    """The processes one test starts, each in a process group of its own; :meth:`close` kills every group."""

    def __init__(self, domain_id):
        self.domain_id = domain_id
        self._started = []

    def env(self, **more):
        """This environment with the test's domain id and localhost discovery."""
        return dict(os.environ, ROS_DOMAIN_ID=str(self.domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", **more)

    def start(self, cmd, env=None, **kw):
        """``cmd`` started (its own session: a kill reaches the processes it starts), stdout and stderr piped as text."""
        kw.setdefault("stdout", subprocess.PIPE)
        kw.setdefault("stderr", subprocess.PIPE)
        p = subprocess.Popen(cmd, env=self.env() if env is None else env, text=True, start_new_session=True, **kw)
        self._started.append(p)
        return p

    def run(self, cmd, timeout=60, input=None, env=None):
        """``cmd`` run to its end (a CompletedProcess); past ``timeout`` seconds its group is killed and TimeoutExpired raised."""
        p = self.start(cmd, env, stdin=None if input is None else subprocess.PIPE)
        try:
            out, err = p.communicate(input, timeout=timeout)
        except subprocess.TimeoutExpired:
            self._kill(p)
            raise
        return subprocess.CompletedProcess(cmd, p.returncode, out, err)

    def start_bringup(self, args, **kw):
        """``python -m hexrotor_control.tools.cli.bringup ARGS --domain-id D`` started (last: a bag's command line starts as the user's)."""
        return self.start([sys.executable, "-m", BRINGUP, *args, "--domain-id", str(self.domain_id)], **kw)

    def run_bringup(self, args, timeout=60):
        """The bringup run to its end."""
        return self.run([sys.executable, "-m", BRINGUP, *args, "--domain-id", str(self.domain_id)], timeout)

    def run_node(self, node, args, timeout=60, input=None):
        """``python -m hexrotor_control.graph.nodes.NODE ARGS`` run to its end."""
        return self.run([sys.executable, "-m", f"{NODES}.{node}", *args], timeout, input)

    def close(self):
        """Kill every group started (what still runs, and anything a process left behind), then reap."""
        for p in self._started:
            self._kill(p)

    @staticmethod
    def _kill(p):
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass  # the group is gone
        try:
            p.wait(timeout=10)
        finally:
            for f in (p.stdin, p.stdout, p.stderr):
                if f is not None:
                    f.close()
