"""A late odometry in the runners: the one kind of ``message_faults`` they fly (the rest need the node graph's topics).

A scenario whose only message fault is ``{topic: odometry, delay: d}`` from ``t = 0`` with no
loss: the node graph's controllers then see, at tick ``k``, the newest sample stamped at
least ``d`` before it, the sample of tick ``k - ceil(d / period)``. The runners (their Python
loop) hand the controllers that sample; before the first one is due they get the first
sample (the graph's controllers would wait for one).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from hexrotor_sim.scenarios.schema import Scenario, ScenarioError


def delay_ticks(sc: Scenario, period: float) -> int:
    """The odometry's delay in ticks of ``period`` (0 without message faults); refuse message faults the runners cannot fly."""
    faults = sc.message_faults
    if not faults:
        return 0
    f = faults[0]
    if len(faults) > 1 or f.topic != "odometry" or f.drop > 0 or f.start > 0 or f.end is not None:
        raise ScenarioError(
            f"scenario {sc.name!r} has message_faults the runners do not fly (they fly one: a constant odometry delay from t = 0,"
            f" no loss); fly it with hexrotor-bringup --scenario {sc.name}"
        )
    return max(0, math.ceil(f.delay / period - 1e-9))


class DelayLine:
    """Each sample's odometry ``delays[b]`` ticks late: called once a tick with the fresh sample (rows: samples), returns the late one."""

    def __init__(self, delays: Sequence[int]) -> None:
        self.delays = np.asarray(delays, dtype=int)
        self.size = int(self.delays.max()) + 1
        self.buf: np.ndarray | None = None
        self.tick = 0

    def __call__(self, p: np.ndarray, v: np.ndarray, q: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Position, velocity, quaternion, body rates of this tick in, those the controllers see out (same shapes)."""
        x = np.concatenate([np.atleast_2d(a) for a in (p, v, q, w)], axis=-1)
        if self.buf is None:
            self.buf = np.repeat(x[None], self.size, axis=0)  # before the first late sample is due: the first sample
        self.buf[self.tick % self.size] = x
        late = self.buf[np.maximum(self.tick - self.delays, 0) % self.size, np.arange(len(self.delays))]
        self.tick += 1
        if np.ndim(p) == 1:
            late = late[0]
        return late[..., 0:3], late[..., 3:6], late[..., 6:10], late[..., 10:13]
