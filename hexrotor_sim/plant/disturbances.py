"""Disturbance profiles d_v(t), d_w(t) for the plant, sampled on the RK4 stage grid.

The plant evaluates the disturbance at ``t``, ``t + h/2`` and ``t + h`` of every step. A
scalar sympy-compiled call costs microseconds per component; instead the profile is
evaluated vectorised for blocks of the half-step grid ``j h / 2`` and looked up. Values are
exactly the expression at those instants (no interpolation); asking for a time off the
grid falls back to a direct evaluation.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from hexrotor_sim.plant.turbulence import DrydenTurbulence
from hexrotor_sim.scenarios.expressions import VectorFunction, sample_many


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
    turbulence : DrydenTurbulence, optional
        Gust velocity added to the last function's value (the wind), on the same grid.
    """

    def __init__(self, *functions: VectorFunction, dt: float, block: int = 4096, turbulence: DrydenTurbulence | None = None) -> None:
        self.functions = functions
        self.turbulence = turbulence
        self.half = dt / 2.0
        self.block = block
        self._start = 0
        self._rows = np.empty((0, 0))

    def fill_into(self, start: int, out: np.ndarray) -> None:
        """Every function's components (rows) at the grid points ``start .. start+n-1`` (columns), written into ``out`` (total, n)."""
        fill_many([self], start, out[None])

    def _fill(self, start: int, n: int) -> None:
        self._rows = np.empty((sum(f.size for f in self.functions), max(n, self.block)))
        self.fill_into(start, self._rows)
        self._start = start

    def grid(self, start: int, n: int) -> np.ndarray:
        """Every function's components (concatenated, rows) at the grid points ``start .. start+n-1`` (columns), shape (total, n)."""
        if not (self._start <= start and start + n <= self._start + self._rows.shape[1]):
            self._fill(start, n)
        return self._rows[:, start - self._start : start - self._start + n]

    def __call__(self, t: float) -> tuple[tuple[float, ...], ...]:
        """Every function's value at time ``t``."""
        x = t / self.half
        j = int(round(x))
        if abs(x - j) > 1e-6 and self.turbulence is None:  # turbulence exists on the grid only: off it, the nearest point
            return tuple(tuple(f(t)) for f in self.functions)
        row = self.grid(j, 1)[:, 0].tolist()
        out, i = [], 0
        for f in self.functions:
            out.append(tuple(row[i : i + f.size]))
            i += f.size
        return tuple(out)


def fill_many(disturbances: Sequence[SampledDisturbance], start: int, out: np.ndarray, rows: Sequence[int] | None = None) -> None:
    """:meth:`SampledDisturbance.fill_into` for many disturbances of one grid and layout, into ``out`` (B, total, n).

    ``disturbances[i]``'s block goes to ``out[rows[i]]`` (``rows`` defaults to 0, 1, ...; other
    rows of ``out`` are left alone). The functions of each slot (d_v, d_w, wind) are grouped by
    shape and each group is evaluated in one call (:func:`~hexrotor_sim.scenarios.expressions.sample_many`),
    with the same bits as one by one.
    """
    rows = list(range(len(disturbances))) if rows is None else list(rows)
    d0 = disturbances[0]
    t = (start + np.arange(out.shape[2])) * d0.half
    col = 0
    for slot, f0 in enumerate(d0.functions):
        k = f0.size
        groups: dict[int, list[int]] = {}
        for i, d in enumerate(disturbances):  # equal keys share one compiled function (a cheap identity to group by)
            groups.setdefault(id(d.functions[slot]._vector), []).append(i)
        for members in groups.values():
            fns = [disturbances[i].functions[slot] for i in members]
            dest = [rows[i] for i in members]
            if dest == list(range(out.shape[0])):  # every row of out, in order (a campaign): straight into it
                sample_many(fns, t, out[:, col : col + k])
                continue
            block = np.empty((len(members), k, out.shape[2]))
            sample_many(fns, t, block)
            out[dest, col : col + k] = block
        col += k
    n = out.shape[2]
    for i, d in enumerate(disturbances):  # turbulence on top of the wind (the last slot)
        if d.turbulence is not None:
            out[rows[i], col - 3 : col] += d.turbulence.values(start, n)
