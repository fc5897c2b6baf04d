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
    """Callable ``t -> (f1(t), f2(t), ...)`` backed by block-wise vectorised evaluation.

    Parameters
    ----------
    *functions : VectorFunction
        For the plant: d_v in m/s^2 (world), d_w in rad/s^2 (body), wind velocity in m/s (world).
    dt : float
        Plant step; samples are cached on the grid ``dt / 2``.
    block : int
        Number of grid points evaluated at once.
    """

    def __init__(self, *functions: VectorFunction, dt: float, block: int = 256) -> None:
        self.functions = functions
        self.half = dt / 2.0
        self.block = block
        self._start = None
        self._rows: list[tuple[tuple[float, ...], ...]] = []

    def _fill(self, start: int) -> None:
        t = (start + np.arange(self.block)) * self.half
        cols = [f.sample(t).tolist() for f in self.functions]
        self._rows = [tuple(tuple(c[i]) for c in cols) for i in range(self.block)]
        self._start = start

    def __call__(self, t: float) -> tuple[tuple[float, ...], ...]:
        """Every function's value at time ``t``."""
        x = t / self.half
        j = int(round(x))
        if abs(x - j) > 1e-6:
            return tuple(tuple(f(t)) for f in self.functions)
        if self._start is None or not (self._start <= j < self._start + self.block):
            self._fill(j)
        return self._rows[j - self._start]
