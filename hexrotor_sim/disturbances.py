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

    def __init__(self, *functions: VectorFunction, dt: float, block: int = 4096) -> None:
        self.functions = functions
        self.half = dt / 2.0
        self.block = block
        self._start = 0
        self._rows = np.empty((0, 0))

    def fill_into(self, start: int, out: np.ndarray) -> None:
        """Every function's components at the grid points ``start .. start+len(out)-1``, written into ``out``."""
        t = (start + np.arange(out.shape[0])) * self.half
        i = 0
        for f in self.functions:
            k = len(f.exprs)
            f.sample_into(t, out[:, i : i + k])
            i += k

    def _fill(self, start: int, n: int) -> None:
        self._rows = np.empty((max(n, self.block), sum(len(f.exprs) for f in self.functions)))
        self.fill_into(start, self._rows)
        self._start = start

    def grid(self, start: int, n: int) -> np.ndarray:
        """Every function's components (concatenated) at the grid points ``start .. start+n-1``, shape (n, total)."""
        if not (self._start <= start and start + n <= self._start + len(self._rows)):
            self._fill(start, n)
        return self._rows[start - self._start : start - self._start + n]

    def __call__(self, t: float) -> tuple[tuple[float, ...], ...]:
        """Every function's value at time ``t``."""
        x = t / self.half
        j = int(round(x))
        if abs(x - j) > 1e-6:
            return tuple(tuple(f(t)) for f in self.functions)
        row = self.grid(j, 1)[0].tolist()
        out, i = [], 0
        for f in self.functions:
            out.append(tuple(row[i : i + len(f.exprs)]))
            i += len(f.exprs)
        return tuple(out)
