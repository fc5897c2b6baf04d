"""The bringup's monitor: waiting for its backlog (:func:`drain`) and the metrics of what it heard (:func:`score`)."""

from __future__ import annotations

import time
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from hexrotor_control.runner.run import RunResult
    from hexrotor_control.tools.bringup.spec import GraphSpec


def drain(executor, monitors: list, expected: list[int | None], idle: float = 3.0, cap: float = 120.0) -> None:  # noqa: ANN001
    """Spin until every monitor holds its expected ticks, or nothing new arrived for ``idle`` s.

    Lockstep topics are KEEP_ALL: a monitor that falls behind slows the graph instead of
    losing messages, so after the sim stops there can be a backlog. Its size depends on the
    machine's load, so the wait is on progress, not on a fixed time (``cap`` bounds it).
    """
    end = time.monotonic() + cap
    last = [-1] * len(monitors)
    last_change = time.monotonic()
    while time.monotonic() < end:
        counts = [m.ticks() for m in monitors]
        if all(e is not None and c >= e for c, e in zip(counts, expected)):
            break
        if counts != last:
            last, last_change = counts, time.monotonic()
        elif time.monotonic() - last_change > idle:
            break
        executor.spin_once(timeout_sec=0.05)



def score(monitor, spec: GraphSpec) -> RunResult:  # noqa: ANN001
    """Metrics of a monitored run of ``spec``, in the runner's result type."""
    from hexrotor_control.runner.run import RunResult, score_series

    run = spec.resolved()
    series = monitor.series()
    res = RunResult(run.scenario.name, run.position_law, run.attitude_law, "ok", series)
    res.metrics = score_series(series, run.scenario)
    return res
