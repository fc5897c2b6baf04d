"""Fixed-memory timing statistics for the nodes (latency, period jitter) and the benchmark; when a process started.

A node records every tick for as long as it runs, so the record must not grow with the
flight: :class:`Histogram` keeps counts in 1 us bins (exact percentiles to 1 us, the exact
maximum), whatever the number of samples.
"""

from __future__ import annotations

import os
import time

import numpy as np


def process_started_at() -> float:
    """When this process started, on ``time.monotonic()``'s clock (one clock for every process on Linux); nan where unknown.

    From ``/proc/self/stat`` (start time in clock ticks since boot, against ``CLOCK_BOOTTIME``): the
    interpreter's own start-up and the imports before any line of ours ran are counted too.
    """
    try:
        with open("/proc/self/stat", encoding="ascii") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        started = int(fields[19]) / os.sysconf("SC_CLK_TCK")  # field 22 of stat(5); fields[0] is field 3
        return time.monotonic() - (time.clock_gettime(time.CLOCK_BOOTTIME) - started)
    except (OSError, ValueError, IndexError, AttributeError):
        return float("nan")


class Histogram:
    """Durations in 1 us bins up to ``limit_us`` (longer ones land in the last bin; the max is exact).

    Parameters
    ----------
    limit_us : int
        Largest duration with its own bin, us.
    """

    def __init__(self, limit_us: int = 100_000) -> None:
        self.bins = np.zeros(limit_us + 1, dtype=np.int64)
        self.limit = limit_us
        self.n = 0
        self.max_ns = 0
        self.total_ns = 0

    def add(self, ns: int) -> None:
        """Count one duration, ns (negative values count as 0)."""
        ns = max(ns, 0)
        us = ns // 1000
        self.bins[us if us < self.limit else self.limit] += 1
        self.n += 1
        self.total_ns += ns
        if ns > self.max_ns:
            self.max_ns = ns

    def percentile(self, q: float) -> float:
        """The ``q``-th percentile, us (upper edge of its bin, at most the max; NaN when empty)."""
        if self.n == 0:
            return float("nan")
        k = int(np.searchsorted(np.cumsum(self.bins), q / 100.0 * self.n, side="left"))
        top = self.max_ns / 1000.0
        return top if k >= self.limit else min(float(k + 1), top)  # the overflow bin: only its max is known

    def summary(self) -> dict[str, float]:
        """``n``, ``p50_us``, ``p99_us``, ``max_us``, ``mean_us``."""
        mean = self.total_ns / self.n / 1000.0 if self.n else float("nan")
        return {"n": self.n, "p50_us": self.percentile(50), "p99_us": self.percentile(99), "max_us": self.max_ns / 1000.0, "mean_us": mean}


class PeriodMonitor:
    """Jitter of a periodic activity: |interval - period| per interval, and the ticks skipped.

    Parameters
    ----------
    period_ns : int
        The nominal period (graph time between the ticks it should run on), ns.
    """

    def __init__(self, period_ns: int) -> None:
        self.period_ns = period_ns
        self.jitter = Histogram()
        self.missed = 0
        self._last_wall: int | None = None
        self._last_tick: int | None = None

    def tick(self, tick_ns: int, wall_ns: int) -> None:
        """The activity ran for graph time ``tick_ns`` at wall time ``wall_ns``."""
        if self._last_tick is not None and self._last_tick > 0:  # from tick 0 on it is start-up (every node answers tick 0 first)
            steps = round((tick_ns - self._last_tick) / self.period_ns)
            if steps > 1:
                self.missed += steps - 1
            if steps == 1:
                self.jitter.add(abs(wall_ns - self._last_wall - self.period_ns))
        self._last_wall, self._last_tick = wall_ns, tick_ns

    def summary(self) -> dict[str, object]:
        """Jitter percentiles (us) and the number of ticks missed."""
        return {"jitter": self.jitter.summary(), "missed": self.missed}
