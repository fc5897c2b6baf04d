"""The position loop's period as one compiled call: reference governor, position law, attitude calculation, anti-windup. No ROS import.

:class:`~hexrotor_control.laws.loops.PositionLoop` runs :func:`position_tick` once per
position period, in a node (50 Hz) and in the runner's Python loop, as
:mod:`hexrotor_control.laws.attitude_kernel` does for the attitude loop: the kernels every
path runs (:func:`~hexrotor_control.laws.trajectory._governor_step`, the laws' through
:func:`position_law`, :func:`~hexrotor_control.laws.attitude_calculation._setpoint`), in the
same order, in one call instead of three with small arrays between them, so the results are
the same bits (``test_compiled``, ``test_kernels``). The runner's compiled loop
(:mod:`hexrotor_control.runner.loop_kernel`) calls :func:`position_tick` too.
"""

from __future__ import annotations

import math

import numpy as np

from hexrotor_control.laws import attitude_calculation, baselines, registry, ta_smrc, trajectory
from hexrotor_control.laws.attitude_calculation import _setpoint
from hexrotor_control.laws.baselines import _v3, pid_position_step, smc_position_step
from hexrotor_control.laws.ta_smrc import _ta_smrc_step
from hexrotor_control.laws.trajectory import _governor_step
from hexrotor_sim._jit import cache_depends_on, njit

#: the compiled position laws by kernel code (:mod:`~hexrotor_control.laws.registry`; None: an attitude-only scenario, no position loop)
POSITION_CODES = {None: -1, **registry.codes(registry.POSITION)}
_TA_SMRC, _SMC, _PID = (registry.code(registry.POSITION, n) for n in ("ta_smrc", "smc", "pid"))


@njit
def position_law(code, dt, p, v, rp, rv, ra, pf, state, frozen, ta_gains):  # noqa: ANN001, ANN201
    """The position law ``code`` on a batch: force (B, 3), surface (B, 3) (NaN for PID; both NaN for a code without a kernel)."""
    if code == _TA_SMRC:
        return _ta_smrc_step(dt, p, v, rp, rv, ra, pf[0:3], pf[3:6], pf[6:9], state, frozen, ta_gains)
    if code == _SMC:
        return smc_position_step(dt, p, v, rp, rv, ra, pf[0:3], pf[3:6], pf[6:9], pf[9], pf[10])
    if code == _PID:
        u = pid_position_step(dt, p, v, rp, rv, ra, pf[0:3], pf[3:6], pf[6:9], pf[9], pf[10], state, frozen)
        return u, np.full(u.shape, np.nan)
    return np.full(p.shape, np.nan), np.full(p.shape, np.nan)


def position_law_arrays(law: object, n: int) -> tuple:
    """A position law's parameters and state in :func:`position_law`'s layout, for ``n`` vehicles.

    ``(code, pf, state, frozen, ta_gains)``: views of the law's own state arrays where it has
    state (updated in place by the kernel; a law's ``reset`` makes new ones), zeros where it
    has none; a law without a compiled kernel: :data:`~hexrotor_control.laws.registry.NO_KERNEL` and zeros.
    """
    pf, state, frozen = np.zeros(11), np.zeros((n, 3)), np.zeros(n, dtype=bool)
    gains = (0.5, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    code = registry.get(registry.POSITION, law.name).code
    if code is None:
        code = registry.NO_KERNEL
    elif code == _TA_SMRC:
        pf[0:9] = np.concatenate([law.c1, law.c2, law.a])
        state, frozen, gains = law.disturbance_estimate.reshape(n, 3), law._frozen, law._gains
    elif code == _SMC:
        pf[:] = [*_v3(law.lam), *_v3(law.ks), *_v3(law.K), law.phi, law.g]
    elif code == _PID:
        pf[:] = [*_v3(law.kp), *_v3(law.ki), *_v3(law.kd), law.integral_max, law.g]
        state, frozen = law.integral.reshape(n, 3), law._frozen
    return (code, pf, state, frozen, tuple(float(x) for x in gains))


#: :func:`position_tick`'s constants, packed by :func:`position_constants` (offsets into one float array)
_DT, _GOV_ON, _CODE, _STOP = range(4)
_GOV_GAINS, _PF, _TA_GAINS, _CALC, _ANTI_WINDUP, _N_CONSTANTS = 4, 10, 21, 29, 34, 35


def position_constants(dt: float, governor: object, law_arrays: tuple, calc: object, stop: bool, anti_windup: bool) -> np.ndarray:
    """What :func:`position_tick` takes that does not change between periods, as one float array.

    The period ``dt``, the reference governor's switch and gains (``governor``: a
    :class:`~hexrotor_control.laws.trajectory.ReferenceGovernor`), the law's code, parameters and
    gains (``law_arrays``: :func:`position_law_arrays`), the attitude calculation's limits
    (``calc``: an :class:`~hexrotor_control.laws.attitude_calculation.AttitudeCalculation`) and
    ``stop`` (a single vehicle: no attitude calculation after a force that is not finite) and
    ``anti_windup`` (the law's: the limits' saturation freezes its adaptation), as
    :func:`~hexrotor_control.laws.attitude_kernel.attitude_constants` packs the attitude loop's:
    the same float64 values, so the results are the same bits.
    """
    code, pf, _, _, gains = law_arrays
    c = np.zeros(_N_CONSTANTS)
    c[_DT], c[_GOV_ON], c[_CODE], c[_STOP] = dt, float(governor.enabled), code, float(stop)
    c[_GOV_GAINS:_PF], c[_PF:_TA_GAINS], c[_TA_GAINS:_CALC] = governor._gains, pf, gains
    c[_CALC:_ANTI_WINDUP] = calc.mass, calc.tan_tilt, calc.thrust_min, calc.thrust_max, float(calc.enabled)
    c[_ANTI_WINDUP] = float(anti_windup)
    return c


@njit(inline=True)
def position_reference(c, p, v, rp, rv, ra, gov_offset, gov_started, gov_clipped, out):  # noqa: ANN001, ANN201
    """:func:`position_tick`'s first phase: the reference the law tracks, into ``out``'s rows 0-2 (position, velocity, acceleration).

    The governor (on in ``c``; its state updated in place) on ``rp``, ``rv``, ``ra``, or
    the reference itself when it is off. A law without a compiled kernel runs between this
    and :func:`position_output`.
    """
    nb = p.shape[0]
    rows = out[0 : 15 * nb].reshape((5, nb, 3))
    gp, gv, ga = rows[0], rows[1], rows[2]
    if c[_GOV_ON] != 0.0:
        g = c[_GOV_GAINS:_PF]
        _governor_step(c[_DT], p, v, rp, rv, ra, gov_offset, gov_started, gov_clipped, (g[0], g[1], g[2], g[3], g[4], g[5]), gp, gv, ga)
    else:
        for b in range(nb):
            for i in range(3):
                gp[b, i], gv[b, i], ga[b, i] = rp[b, i], rv[b, i], ra[b, i]


@njit(inline=True)
def position_output(c, u, surface, yaw, frozen, gov_clipped, out):  # noqa: ANN001, ANN201
    """:func:`position_tick`'s last phase, after the law's force ``u`` and ``surface`` (B, 3); False when ``stop`` and a force is not finite.

    ``u`` and ``surface`` into ``out``'s rows 3 and 4, then (unless ``stop`` and a force is
    not finite) the attitude calculation at ``yaw`` into ``out``'s setpoints and the
    saturation into ``frozen`` (a law with anti-windup, in ``c``) and ``gov_clipped``.
    """
    nb = u.shape[0]
    rows = out[0 : 15 * nb].reshape((5, nb, 3))
    sp = out[15 * nb : 23 * nb].reshape((nb, 8))
    finite = True
    for b in range(nb):
        for i in range(3):
            rows[3, b, i], rows[4, b, i] = u[b, i], surface[b, i]
            if not math.isfinite(u[b, i]):
                finite = False
    if c[_STOP] != 0.0 and not finite:
        return False
    anti_windup = c[_ANTI_WINDUP] != 0.0
    calc = c[_CALC:_ANTI_WINDUP]
    for b in range(nb):
        ux, uy, uz = u[b, 0], u[b, 1], u[b, 2]
        sat = False
        if math.isfinite(ux) and math.isfinite(uy) and math.isfinite(uz):
            r = _setpoint(ux, uy, uz, yaw, calc[0], calc[1], calc[2], calc[3], calc[4] > 0.5)
            sp[b, 0], sp[b, 1], sp[b, 2], sp[b, 3] = r[0], r[1], r[2], r[3]
            sp[b, 4], sp[b, 5], sp[b, 6], sp[b, 7] = 1.0 if r[4] else 0.0, r[5], r[6], r[7]
            sat = r[4]
        else:
            for i in range(8):
                sp[b, i] = np.nan
        if anti_windup:
            frozen[b] = sat
        gov_clipped[b] = sat
    return True


@njit
def position_tick(c, p, v, rp, rv, ra, yaw, gov_offset, gov_started, gov_clipped, state, frozen, out):  # noqa: ANN001, ANN201
    """One position period of a batch (arrays with a leading batch axis B); False when ``stop`` and a force is not finite.

    ``c``: the constants (:func:`position_constants`). The governor (on in ``c``; its state
    ``gov_offset``, ``gov_started``, ``gov_clipped`` updated in place) turns the reference
    ``rp``, ``rv``, ``ra`` into the one the law (:func:`position_law`, its state ``state``,
    ``frozen``) tracks; then, unless ``stop`` and a vehicle's force is not finite (a single
    vehicle's loop raises), the attitude calculation with the limits (mass, tan tilt, thrust
    min, max, enabled) at ``yaw`` and the saturation back into the law (with anti-windup) and the
    governor. ``out`` (23 B,) receives the governed reference (position, velocity,
    acceleration), the force and the law's surface as (5, B, 3), then the setpoints as (B, 8:
    roll, pitch, yaw, thrust, saturated, limited force; NaN for a force that is not finite).
    The phases :func:`position_reference`, the law, :func:`position_output`.
    """
    nb = p.shape[0]
    position_reference(c, p, v, rp, rv, ra, gov_offset, gov_started, gov_clipped, out)
    rows = out[0 : 15 * nb].reshape((5, nb, 3))
    t, pf = c[_TA_GAINS:_CALC], c[_PF:_TA_GAINS]
    u, surface = position_law(int(c[_CODE]), c[_DT], p, v, rows[0], rows[1], rows[2], pf, state, frozen, (t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7]))
    return position_output(c, u, surface, yaw, frozen, gov_clipped, out)


#: the modules whose kernels are compiled into these: an edit in one recompiles them
cache_depends_on((position_law, position_reference, position_output, position_tick), (attitude_calculation, baselines, registry, ta_smrc, trajectory))
