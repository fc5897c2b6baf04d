"""Disturbance profiles d_v(t), d_w(t) for the plant, sampled on the RK4 stage grid.

The plant evaluates the disturbance at ``t``, ``t + h/2`` and ``t + h`` of every step. A
scalar sympy-compiled call costs microseconds per component; instead the profile is
evaluated vectorised for blocks of the half-step grid ``j h / 2`` and looked up. Values are
exactly the expression at those instants (no interpolation); asking for a time off the
grid falls back to a direct evaluation.
"""

from __future__ import annotations

import numpy as np

from .expressions import VectorFunction


class SampledDisturbance:
    """Callable ``t -> (d_v, d_w)`` backed by block-wise vectorised evaluation.

    Parameters
    ----------
    acceleration, angular_acceleration : VectorFunction
        d_v in m/s^2 (world) and d_w in rad/s^2 (body).
    dt : float
        Plant step; samples are cached on the grid ``dt / 2``.
    block : int
        Number of grid points evaluated at once.
    """

    def __init__(self, acceleration: VectorFunction, angular_acceleration: VectorFunction, dt: float, block: int = 256) -> None:
        self.acc, self.ang = acceleration, angular_acceleration
        self.half = dt / 2.0
        self.block = block
        self._start = None
        self._rows: list[tuple[tuple[float, ...], tuple[float, ...]]] = []

    def _fill(self, start: int) -> None:
        t = (start + np.arange(self.block)) * self.half
        dv = self.acc.sample(t).tolist()
        dw = self.ang.sample(t).tolist()
        self._rows = [(tuple(a), tuple(b)) for a, b in zip(dv, dw)]
        self._start = start

    def __call__(self, t: float) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """Disturbance at time ``t``."""
        x = t / self.half
        j = int(round(x))
        if abs(x - j) > 1e-6:
            return tuple(self.acc(t)), tuple(self.ang(t))
        if self._start is None or not (self._start <= j < self._start + self.block):
            self._fill(j)
        return self._rows[j - self._start]
