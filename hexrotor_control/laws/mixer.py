"""Control allocation: collective thrust and body torques -> six rotor speeds (eq. 37).

``w^2 = M^+ [T, tau]`` with ``M`` from :attr:`hexrotor_sim.plant.airframe.Airframe.allocation_matrix`
(the one definition of the geometry). Rotor squared speeds are bounded to
``[w_min^2, w_max^2]``; when the request does not fit, allocation is *thrust first*: the
torque part is scaled by the largest ``alpha in [0, 1]`` for which every rotor stays in
range (attitude authority is traded before lift), and ``saturated`` is reported.

With a known rotor efficiency vector (a failed rotor has efficiency 0) and
``reallocate = True`` the pseudo-inverse is taken of ``M diag(eta)`` over the rotors that
still work, so the remaining five carry thrust and torque: the hexarotor's redundancy.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from hexrotor_sim._jit import njit
from hexrotor_sim.plant.airframe import Airframe

_WEIGHTS = np.array([1e4, 1e2, 1e2, 1.0])
_TIKHONOV = 1e-1  # weight of the pull towards the pseudo-inverse solution (unknowns scaled to ~1)


@njit
def _cholesky_into(wm, src, n, dst):  # noqa: ANN001, ANN202
    """``wm[dst, :n, :n]`` (lower part) = the Cholesky factor of the symmetric positive definite ``wm[src, :n, :n]``.

    Plain loops: no LAPACK call, whose overhead is microseconds, and no allocation. The work
    arrays are indexed, not sliced: in a compiled loop each view made is a reference count
    taken and dropped (atomic operations), which cost more than this arithmetic.
    """
    for j in range(n):
        d = wm[src, j, j]
        for p in range(j):
            d -= wm[dst, j, p] * wm[dst, j, p]
        wm[dst, j, j] = math.sqrt(d)
        for i in range(j + 1, n):
            v = wm[src, i, j]
            for p in range(j):
                v -= wm[dst, i, p] * wm[dst, j, p]
            wm[dst, i, j] = v / wm[dst, j, j]


@njit
def _cholesky_solve_into(wm, fac, wv, src, n, dst):  # noqa: ANN001, ANN202
    """``wv[dst, :n] = h^-1 wv[src, :n]`` from ``h``'s Cholesky factor ``wm[fac]`` (:func:`_cholesky_into`)."""
    for i in range(n):
        v = wv[src, i]
        for p in range(i):
            v -= wm[fac, i, p] * wv[dst, p]
        wv[dst, i] = v / wm[fac, i, i]
    for i in range(n - 1, -1, -1):
        v = wv[dst, i]
        for p in range(i + 1, n):
            v -= wm[fac, p, i] * wv[dst, p]
        wv[dst, i] = v / wm[fac, i, i]


#: rows of the bounded problem at most (4 requests + one Tikhonov row per rotor) and unknowns at most (rotors)
_ROWS, _COLS = 10, 6
#: the work vectors (rows of :func:`_workspace`'s first array): the bounded problem's right-hand side, a.T b, the
#: solution, the unconstrained one, the free set's right-hand side and solution, the gradient, the pseudo-inverse
#: solution, the bounded problem's solution, the request
_B, _G, _X, _Y, _RHS, _TARGET, _GRAD, _PRIOR, _SOL, _WANT = range(10)
#: the work matrices (of the second): the bounded problem's, the normal matrix, it over the free set, its Cholesky
#: factor; then the factor over each free set (one per bit mask), which :func:`_box_lsq_into` keeps for its next
#: call on the same matrix
_A, _H, _HF, _C_ALL, _C_MASK = range(5)
#: the integer rows (of the third): bound state, free set, working rotors, which free sets' factors are kept
_STATE, _FREE, _WORKING, _KEPT = range(4)


@njit
def _workspace():  # noqa: ANN202
    """The bounded solver's work arrays (vectors, matrices, integers): allocated once per batch, not per call."""
    return np.empty((10, _ROWS)), np.empty((_C_MASK + (1 << _COLS), _ROWS, _COLS)), np.empty((4, 1 << _COLS), dtype=np.int64)


@njit
def box_lsq(a: np.ndarray, b: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """``argmin ||a x - b||`` subject to ``lo <= x <= hi`` (``a`` with full column rank: a strictly convex problem).

    Primal active-set method on the normal equations (a few unknowns: the working rotors),
    from the clipped unconstrained solution: free variables are solved for with the bound ones
    fixed; a step that leaves the box stops at the first bound and fixes it; at the
    free optimum, the bound variable whose gradient most wants it back inside is released.
    The solution is unique, so this gives the same answer as any exact solver (scipy's BVLS
    in ``test_controllers``), in microseconds instead of a millisecond. At most 10 rows and
    6 unknowns (:func:`_box_lsq_into`'s work arrays).
    """
    wv, wm, wi = _workspace()
    out = np.empty(a.shape[1])
    _box_lsq_into(a, b, a.shape[0], a.shape[1], lo, hi, wv, wm, wi, out, False)
    return out


@njit
def _box_lsq_into(a, b, nr, k, lo, hi, wv, wm, wi, x_out, same_a):  # noqa: ANN001, ANN202
    """:func:`box_lsq` of ``a[:nr, :k]``, ``b[:nr]`` into ``x_out[:k]``, on the work arrays of :func:`_workspace` (no allocation).

    ``same_a``: ``a`` is the previous call's on these work arrays (only ``b`` differs), whose
    normal matrix and Cholesky factors (of it and of it over each free set met) are kept
    there and used again: the same numbers as computing them anew, without the work.
    """
    if not same_a:
        for i in range(k):  # h = a.T a: small, plain loops beat a BLAS call's overhead
            for j in range(k):
                acc = 0.0
                for r in range(nr):
                    acc += a[r, i] * a[r, j]
                wm[_H, i, j] = acc
        _cholesky_into(wm, _H, k, _C_ALL)
        for i in range(1 << _COLS):
            wi[_KEPT, i] = 0
    gmax = 0.0
    for i in range(k):
        acc = 0.0
        for r in range(nr):
            acc += a[r, i] * b[r]
        wv[_G, i] = acc
        v = abs(acc)
        if v > gmax or v != v:  # np.abs(g).max(), NaN included
            gmax = v
    _cholesky_solve_into(wm, _C_ALL, wv, _G, k, _Y)
    for i in range(k):
        wv[_X, i] = wv[_Y, i]
        wi[_STATE, i] = 0  # 0 free, -1 at lo, +1 at hi
        if wv[_X, i] <= lo:
            wv[_X, i], wi[_STATE, i] = lo, -1
        elif wv[_X, i] >= hi:
            wv[_X, i], wi[_STATE, i] = hi, 1
    for _ in range(10 * k + 10):
        nf = mask = 0
        for i in range(k):
            if wi[_STATE, i] == 0:
                wi[_FREE, nf] = i
                nf += 1
                mask |= 1 << i
        if nf:
            for p in range(nf):
                fp = wi[_FREE, p]
                v = wv[_G, fp]
                for j in range(k):
                    if wi[_STATE, j] != 0:
                        v -= wm[_H, fp, j] * wv[_X, j]
                wv[_RHS, p] = v
            fac = _C_MASK + mask  # the factor of h over this free set
            if not wi[_KEPT, mask]:
                for p in range(nf):
                    for q in range(nf):
                        wm[_HF, p, q] = wm[_H, wi[_FREE, p], wi[_FREE, q]]
                _cholesky_into(wm, _HF, nf, fac)
                wi[_KEPT, mask] = 1
            _cholesky_solve_into(wm, fac, wv, _RHS, nf, _TARGET)
            step = 1.0
            block = -1
            for j in range(nf):
                i = wi[_FREE, j]
                d = wv[_TARGET, j] - wv[_X, i]
                if wv[_TARGET, j] < lo and d < 0.0:
                    t = (lo - wv[_X, i]) / d
                    if t < step:
                        step, block = t, j
                elif wv[_TARGET, j] > hi and d > 0.0:
                    t = (hi - wv[_X, i]) / d
                    if t < step:
                        step, block = t, j
            for j in range(nf):
                i = wi[_FREE, j]
                wv[_X, i] += step * (wv[_TARGET, j] - wv[_X, i])
            if block >= 0:
                i = wi[_FREE, block]
                if wv[_TARGET, block] < lo:
                    wv[_X, i], wi[_STATE, i] = lo, -1
                else:
                    wv[_X, i], wi[_STATE, i] = hi, 1
                continue
        for i in range(k):  # KKT: at lo the gradient must be >= 0, at hi <= 0
            acc = 0.0
            for j in range(k):
                acc += wm[_H, i, j] * wv[_X, j]
            wv[_GRAD, i] = acc - wv[_G, i]
        worst, release = 0.0, -1
        for i in range(k):
            st = wi[_STATE, i]
            v = -wv[_GRAD, i] if st == -1 else (wv[_GRAD, i] if st == 1 else 0.0)
            if v > worst:
                worst, release = v, i
        if release < 0 or worst <= 1e-14 * (1.0 + gmax):
            break
        wi[_STATE, release] = 0
    for i in range(k):
        x_out[i] = wv[_X, i]


@njit
def _allocate(pinv, thrust, torque, lo, hi, w2):  # noqa: ANN001, ANN201
    """Write ``w2 = pinv [T, tau]`` for a batch (thrust (B,), torque (B, 3), w2 (B, 6)); True per vehicle out of [lo, hi].

    ``pinv`` is (1, 6, 4) (shared) or (B, 6, 4) (one per vehicle).
    """
    nb = thrust.shape[0]
    out = np.zeros(nb, dtype=np.bool_)
    for b in range(nb):
        p = b if pinv.shape[0] > 1 else 0  # indexed, not a view per vehicle (a reference count)
        t, tx, ty, tz = thrust[b], torque[b, 0], torque[b, 1], torque[b, 2]
        for i in range(6):
            x = pinv[p, i, 0] * t + pinv[p, i, 1] * tx + pinv[p, i, 2] * ty + pinv[p, i, 3] * tz
            w2[b, i] = x
            if x < lo or x > hi:
                out[b] = True
    return out


class Mixer:
    """Pseudo-inverse allocation with thrust-first saturation handling.

    Parameters
    ----------
    airframe : Airframe
        Nominal airframe (geometry, coefficients, rotor speed range).
    reallocate : bool
        Recompute the allocation over working rotors when efficiencies change.
    batch : int, optional
        Allocate for this many vehicles at once (each may have its own rotor efficiencies).
    conditioning_speed : float, optional
        Rotor speed (rad/s) whose square is the bounded solver's unit (default the airframe's
        top speed). It sets the Tikhonov term's weight relative to the others, so a mixer with
        its top speed lifted far above the nominal (``rotor_speed_max``) keeps the nominal's.
    """

    def __init__(self, airframe: Airframe, reallocate: bool = True, batch: int | None = None, conditioning_speed: float | None = None) -> None:
        self.airframe = airframe
        self.reallocate = reallocate
        self.batch = batch
        self.m = airframe.allocation_matrix
        self.w2_min = airframe.rotor_speed_min**2
        self.w2_max = airframe.rotor_speed_max**2
        self.w2_unit = (conditioning_speed or airframe.rotor_speed_max) ** 2
        self.efficiency = np.ones(6) if batch is None else np.ones((batch, 6))
        self._pinv = np.ascontiguousarray(np.linalg.pinv(self.m))[None]  # (1, 6, 4) shared, (B, 6, 4) once rows differ
        self.saturated: bool | np.ndarray = False if batch is None else np.zeros(batch, dtype=bool)

    def set_efficiency(self, efficiency: Sequence[float], row: int | None = None) -> None:
        """Tell the mixer each rotor's thrust efficiency (0 = failed); ``row``: of that vehicle of a batch."""
        eff = np.clip(np.asarray(efficiency, dtype=float), 0.0, 1.0)
        if self.batch is None:
            self.efficiency = eff
        else:
            self.efficiency[row] = eff
        if self.reallocate:
            working = eff > 1e-3
            mm = self.m * eff
            pinv = np.zeros((6, 4))
            pinv[working] = np.linalg.pinv(mm[:, working])
            if self.batch is None:
                self._pinv = np.ascontiguousarray(pinv)[None]
            else:
                if self._pinv.shape[0] == 1:
                    self._pinv = np.repeat(self._pinv, self.batch, axis=0)
                self._pinv[row] = pinv

    def mix(self, thrust: float | np.ndarray, torque: np.ndarray) -> np.ndarray:
        """Rotor speeds (rad/s) for collective thrust (N) and body torque (N m); (B,) and (B, 3) for a batch."""
        torque = np.asarray(torque, dtype=float)
        if self.batch is None:
            w2 = np.empty(6)
            if _allocate(self._pinv, np.array([float(thrust)]), torque.reshape(1, 3), self.w2_min, self.w2_max, w2.reshape(1, 6))[0]:
                w2, met = self._bounded_lsq(thrust, torque)
                self.saturated = not met.all()
            else:
                self.saturated = False
            return np.sqrt(w2)
        thrust = np.asarray(thrust, dtype=float)
        w2 = np.empty((self.batch, 6))
        out = _allocate(self._pinv, thrust, torque, self.w2_min, self.w2_max, w2)
        self.saturated = _bounded_rows(self.m, self.efficiency, self._pinv, thrust, torque, out, self.w2_min, self.w2_max, self.w2_unit, w2)
        return np.sqrt(w2)

    def _bounded_lsq(self, thrust: float, torque: np.ndarray, row: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Best squared speeds within range, and which of thrust/roll/pitch/yaw they meet (see :func:`_bounded`)."""
        eff = self.efficiency if row is None else self.efficiency[row]
        pinv = self._pinv[0 if row is None or self._pinv.shape[0] == 1 else row]
        return _bounded(self.m, eff, pinv, float(thrust), np.asarray(torque, dtype=float), self.w2_min, self.w2_max, self.w2_unit)


@njit
def _bounded(m, eff, pinv, thrust, torque, w2_min, w2_max, w2_unit):  # noqa: ANN001, ANN202
    """Best squared speeds within ``[w2_min, w2_max]`` for a request that does not fit, and which of T/roll/pitch/yaw are met (:func:`_bounded_into`)."""
    wv, wm, wi = _workspace()
    out = np.empty((1, 6))
    met = np.empty(4, dtype=np.bool_)
    e, p = eff.reshape(1, 6), pinv.reshape(1, 6, 4)
    _bounded_into(m, e, 0, p, 0, thrust, torque[0], torque[1], torque[2], w2_min, w2_max, w2_unit, wv, wm, wi, out, 0, met, False)
    return out[0], met


@njit
def _bounded_into(m, eff, eb, pinv, pb, thrust, tx, ty, tz, w2_min, w2_max, w2_unit, wv, wm, wi, out, ob, met, same_eff):  # noqa: ANN001, ANN202, PLR0913
    """Best squared speeds within ``[w2_min, w2_max]`` for a request that does not fit (into ``out[ob]``, 6) and which of T/roll/pitch/yaw are met (``met``, 4).

    The rotors' efficiencies are ``eff[eb]``, the pseudo-inverse ``pinv[pb]``.
    Weighted least squares (thrust first: weights 1e4, 1e2, 1e2, 1) over the working rotors.
    The redundant rotors make the bounded problem's solution set a segment or polygon; a
    small Tikhonov term towards the (unbounded) pseudo-inverse solution makes it strictly
    convex, so the answer is unique and continuous in the request (no jumps between equally
    good allocations, which would be rotor chatter). On the work arrays of :func:`_workspace`:
    no allocation. ``same_eff``: the previous call on these work arrays had the same ``m``,
    ``eff[eb]`` and ``w2_unit``, so the problem's matrix is the one they hold (and its factors,
    :func:`_box_lsq_into`'s ``same_a``).
    """
    wv[_WANT, 0], wv[_WANT, 1], wv[_WANT, 2], wv[_WANT, 3] = thrust, tx, ty, tz
    k = 0
    for j in range(6):
        if eff[eb, j] > 1e-3:
            wi[_WORKING, k] = j
            k += 1
    scale = 1.0 / w2_unit  # condition the problem: unknowns in units of w_max^2 (the nominal's)
    for i in range(6):  # the pseudo-inverse solution, the Tikhonov term's target
        acc = 0.0
        for j in range(4):
            acc += pinv[pb, i, j] * wv[_WANT, j]
        wv[_PRIOR, i] = acc
    for r in range(4 + k):
        wv[_B, r] = 0.0
        if not same_eff:
            for j in range(k):
                wm[_A, r, j] = 0.0
    for r in range(4):
        wv[_B, r] = wv[_WANT, r] * _WEIGHTS[r]
        if not same_eff:
            for j in range(k):
                wj = wi[_WORKING, j]
                wm[_A, r, j] = m[r, wj] * eff[eb, wj] * _WEIGHTS[r] / scale  # (m * eff) [r, j], the effective allocation
    for j in range(k):
        wm[_A, 4 + j, j] = _TIKHONOV
        wv[_B, 4 + j] = _TIKHONOV * wv[_PRIOR, wi[_WORKING, j]] * scale
    _box_lsq_into(wm[_A], wv[_B], 4 + k, k, w2_min * scale, 1.0 if w2_unit == w2_max else w2_max * scale, wv, wm, wi, wv[_SOL], same_eff)
    for i in range(6):
        out[ob, i] = 0.0
    for j in range(k):
        out[ob, wi[_WORKING, j]] = min(max(wv[_SOL, j] / scale, w2_min), w2_max)
    for r in range(4):
        acc = 0.0
        for j in range(6):
            acc += m[r, j] * eff[eb, j] * out[ob, j]
        met[r] = abs(acc - wv[_WANT, r]) <= 1e-6 * max(1.0, abs(wv[_WANT, r]))


@njit
def _bounded_rows(m, eff, pinv, thrust, torque, flagged, w2_min, w2_max, w2_unit, w2):  # noqa: ANN001, ANN201
    """:func:`_bounded` for the flagged vehicles of a batch (their rows of ``w2`` replaced); saturated per vehicle (``flagged`` itself when none is)."""
    nb = thrust.shape[0]
    if not flagged.any():  # the usual tick: no work arrays, and no row saturated
        return flagged
    saturated = np.zeros(nb, dtype=np.bool_)
    wv, wm, wi = _workspace()
    met = np.empty(4, dtype=np.bool_)
    last = -1  # the row whose problem the work arrays hold
    for b in range(nb):
        if not flagged[b] or not (np.isfinite(thrust[b]) and np.isfinite(torque[b, 0]) and np.isfinite(torque[b, 1]) and np.isfinite(torque[b, 2])):
            continue  # a dead vehicle's NaNs stay NaN
        same = last >= 0
        for j in range(6):
            if same and eff[b, j] != eff[last, j]:
                same = False
        pb = b if pinv.shape[0] > 1 else 0
        _bounded_into(m, eff, b, pinv, pb, thrust[b], torque[b, 0], torque[b, 1], torque[b, 2], w2_min, w2_max, w2_unit, wv, wm, wi, w2, b, met, same)
        last = b
        saturated[b] = not (met[0] and met[1] and met[2] and met[3])
    return saturated
