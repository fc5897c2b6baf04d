"""The attitude loop's period as one compiled call: command filter, attitude law, mixer, anti-windup. No ROS import.

:class:`~hexrotor_control.laws.loops.AttitudeLoop` runs :func:`attitude_tick` once per
attitude period, in a node (250 Hz) and in the runner's Python loop. The three pieces called
one by one from Python cost about 12 us a period on one vehicle, most of it numba's argument
handling and the small arrays between the calls, not arithmetic; one call of the same kernels
costs a few. The kernels are the ones every path runs (:func:`~hexrotor_control.laws.command_filter._filter_step`,
the laws' through :func:`attitude_law`, :func:`~hexrotor_control.laws.mixer._allocate` and
:func:`~hexrotor_control.laws.mixer._bounded_rows`), in the same order, so the results are the
same bits (``test_kernels``, ``test_compiled``). The runner's compiled loop
(:mod:`hexrotor_control.runner.loop_kernel`) calls :func:`attitude_tick` too.
"""

from __future__ import annotations

import math

import numpy as np

from hexrotor_control.laws import baselines, command_filter, ga_stsmc, mixer, registry
from hexrotor_control.laws.baselines import _v3, pid_attitude_step, smc_attitude_step
from hexrotor_control.laws.command_filter import _filter_step
from hexrotor_control.laws.ga_stsmc import _ga_stsmc_step
from hexrotor_control.laws.mixer import _allocate, _bounded_rows
from hexrotor_sim._jit import cache_depends_on, njit

#: the compiled attitude laws by kernel code (:mod:`~hexrotor_control.laws.registry`)
ATTITUDE_CODES = registry.codes(registry.ATTITUDE)
_GA_STSMC, _SMC, _PID = (registry.code(registry.ATTITUDE, n) for n in ("ga_stsmc", "smc", "pid"))


@njit
def attitude_law(code, dt, eta, w, ed, edd, eddd, af, inertia, k1, k2, integral, noise, frozen, ga_gains):  # noqa: ANN001, ANN201
    """The attitude law ``code`` on a batch: torque (B, 3), surface (B, 3) (NaN for PID; both NaN for a code without a kernel)."""
    if code == _GA_STSMC:
        return _ga_stsmc_step(dt, eta, w, ed, edd, eddd, af[0:3], inertia, k1, k2, integral, noise, frozen, ga_gains)
    if code == _SMC:
        return smc_attitude_step(dt, eta, w, ed, edd, eddd, af[0:3], af[3:6], af[6:9], af[9], inertia, af[10] != 0.0)
    if code == _PID:
        tau = pid_attitude_step(dt, eta, w, ed, edd, eddd, af[0:3], af[3:6], af[6:9], af[9], inertia, integral, frozen, af[10] != 0.0)
        return tau, np.full(tau.shape, np.nan)
    return np.full(eta.shape, np.nan), np.full(eta.shape, np.nan)


def attitude_law_arrays(law: object, n: int) -> tuple:
    """An attitude law's parameters and state in :func:`attitude_law`'s layout, for ``n`` vehicles.

    ``(code, af, inertia, k1, k2, integral, noise, frozen, ga_gains)``: views of the law's own
    state arrays where it has state (updated in place by the kernel; a law's ``reset`` makes new
    ones, so take them again after it), zeros where it has none; a law without a compiled
    kernel: :data:`~hexrotor_control.laws.registry.NO_KERNEL` and zeros.
    """
    af = np.zeros(11)  # the law's gains, then (slot 10) its kinematics: 1.0 for R(eta)
    zeros3, never = np.zeros((n, 3)), np.zeros(n, dtype=bool)
    k1 = k2 = integral = zeros3
    noise, frozen = np.zeros((n, 6)), never
    gains = (0.0,) * 18
    code = registry.get(registry.ATTITUDE, law.name).code
    if code is None:
        code = registry.NO_KERNEL
    elif code == _GA_STSMC:
        af[0:3] = law.c3
        k1, k2, integral = law.k1.reshape(n, 3), law.k2.reshape(n, 3), law.integral.reshape(n, 3)
        noise, frozen, gains = law.noise, law._frozen, law._gains
        af[10] = gains[16]
    elif code == _SMC:
        af[:] = [*_v3(law.c), *_v3(law.ks), *_v3(law.K), law.phi, float(law.euler)]
    elif code == _PID:
        af[:] = [*_v3(law.kp), *_v3(law.ki), *_v3(law.kd), law.integral_max, float(law.euler)]
        integral, frozen = law.integral.reshape(n, 3), law._frozen
    return (code, af, _v3(law.inertia), k1, k2, integral, noise, frozen, tuple(float(x) for x in gains))


#: :func:`attitude_tick`'s constants, packed by :func:`attitude_constants` (offsets into one float array)
_DT, _FILT_ON, _FILT_FF, _CODE, _STOP, _W2_MIN, _W2_MAX, _W2_UNIT = range(8)
_COEF, _AF, _INERTIA, _GA_GAINS, _MIX_M, _ANTI_WINDUP, _N_CONSTANTS = 8, 18, 29, 32, 50, 74, 75


def attitude_constants(dt: float, filt: object, law_arrays: tuple, mixer: object, stop: bool, anti_windup: bool) -> np.ndarray:
    """What :func:`attitude_tick` takes that does not change between periods, as one float array.

    The period ``dt``, the command filter's switch, coefficients and acceleration feed-forward
    (``filt``: a :class:`~hexrotor_control.laws.command_filter.CommandFilter`), the law's code,
    parameters, inertia and gains (``law_arrays``: :func:`attitude_law_arrays`), the mixer's
    matrix and squared-speed bounds (``mixer``: a :class:`~hexrotor_control.laws.mixer.Mixer`;
    its efficiencies and pseudo-inverse change with a rotor fault and are passed per call),
    ``stop`` (a single vehicle: nothing mixed after a torque that is not finite) and
    ``anti_windup`` (the law's: rotor saturation freezes its adaptation). One array
    instead of thirteen arguments: numba's unpacking of each argument costs more than the
    period's arithmetic. The same float64 values, so the results are the same bits.
    """
    code, af, inertia, _, _, _, _, _, gains = law_arrays
    c = np.zeros(_N_CONSTANTS)
    c[_DT], c[_FILT_ON], c[_FILT_FF], c[_CODE], c[_STOP] = dt, float(filt.enabled), float(filt.acceleration_feedforward), code, float(stop)
    c[_W2_MIN], c[_W2_MAX], c[_W2_UNIT] = mixer.w2_min, mixer.w2_max, mixer.w2_unit
    c[_COEF:_AF], c[_AF:_INERTIA], c[_INERTIA:_GA_GAINS], c[_GA_GAINS:_MIX_M] = filt._coef, af, inertia, gains
    c[_MIX_M:_ANTI_WINDUP] = np.asarray(mixer.m, dtype=float).reshape(24)  # the 4x6 allocation matrix, row-major
    c[_ANTI_WINDUP] = float(anti_windup)
    return c


@njit(inline=True)
def attitude_reference(c, r, rd, filt_x, filt_v, out):  # noqa: ANN001, ANN201
    """:func:`attitude_tick`'s first phase: the filtered setpoint the law tracks, into ``out``'s rows 0-2 (value, rate, acceleration).

    The command filter (on in ``c``; state ``filt_x``, ``filt_v`` started) on the held
    setpoint angles ``r`` with the fed-forward rate ``rd``, its acceleration times the
    feed-forward fraction; ``r`` itself (rate and acceleration zero) when it is off. A law
    without a compiled kernel runs between this and :func:`attitude_output`.
    """
    nb = r.shape[0]
    rows = out[0 : 15 * nb].reshape((5, nb, 3))
    ed, edd, eddd = rows[0], rows[1], rows[2]
    if c[_FILT_ON] != 0.0:
        _filter_step(r, rd, filt_x, filt_v, c[_COEF:_AF], ed, edd, eddd)
        filt_ff = c[_FILT_FF]
        if filt_ff != 1.0:
            for b in range(nb):
                for i in range(3):
                    eddd[b, i] *= filt_ff
    else:
        for b in range(nb):
            for i in range(3):
                ed[b, i], edd[b, i], eddd[b, i] = r[b, i], 0.0, 0.0


@njit(inline=True)
def attitude_output(c, tau, surface, thrust, frozen, mix_eff, mix_pinv, out):  # noqa: ANN001, ANN201
    """:func:`attitude_tick`'s last phase, after the law's torque ``tau`` and ``surface`` (B, 3); False when ``stop`` and a torque is not finite.

    ``tau`` and ``surface`` into ``out``'s rows 3 and 4, then (unless ``stop`` and a torque
    is not finite) the mixer for ``thrust`` into ``out``'s rotor speeds and saturated flags,
    and the saturation into ``frozen`` (a law with anti-windup, in ``c``).
    """
    nb = tau.shape[0]
    rows = out[0 : 15 * nb].reshape((5, nb, 3))
    cmd = out[15 * nb : 21 * nb].reshape((nb, 6))
    finite = True
    for b in range(nb):
        for i in range(3):
            rows[3, b, i], rows[4, b, i] = tau[b, i], surface[b, i]
            if not math.isfinite(tau[b, i]):
                finite = False
    if c[_STOP] != 0.0 and not finite:
        return False
    anti_windup = c[_ANTI_WINDUP] != 0.0
    w2_min, w2_max = c[_W2_MIN], c[_W2_MAX]
    mix_m = c[_MIX_M:_ANTI_WINDUP].reshape((4, 6))
    w2 = cmd  # the squared speeds where the speeds go, then their roots in place
    flagged = _allocate(mix_pinv, thrust, tau, w2_min, w2_max, w2)
    sat = _bounded_rows(mix_m, mix_eff, mix_pinv, thrust, tau, flagged, w2_min, w2_max, c[_W2_UNIT], w2)
    for b in range(nb):
        for i in range(6):
            cmd[b, i] = math.sqrt(w2[b, i])
        out[21 * nb + b] = 1.0 if sat[b] else 0.0
        if anti_windup:
            frozen[b] = sat[b]
    return True


@njit
def attitude_tick(c, r, rd, thrust, eta, w, filt_x, filt_v, k1, k2, integral, noise, frozen, mix_eff, mix_pinv, out):  # noqa: ANN001, ANN201
    """One attitude period of a batch (arrays with a leading batch axis B); False when ``stop`` and a torque is not finite.

    ``c``: the constants (:func:`attitude_constants`). The command filter (on in ``c``; state
    ``filt_x``, ``filt_v`` started) on the held setpoint angles ``r`` with the fed-forward rate
    ``rd``, its acceleration times the feed-forward fraction; the law (:func:`attitude_law`,
    its state ``k1`` ... ``frozen``); then, unless ``stop`` and a vehicle's torque is not
    finite (nothing is mixed then: a single vehicle's loop raises), the mixer for ``thrust``
    (B,) with the efficiencies ``mix_eff`` (B or 1, 6) and pseudo-inverse ``mix_pinv``: the
    pseudo-inverse allocation, the bounded solver where it does not fit, and saturation frozen
    into the law's adaptation (a law with anti-windup). ``out`` (22 B,) receives the
    filter's value, rate and acceleration, the torque and the law's surface as (5, B, 3), then
    the rotor speeds as (B, 6), then saturated (1.0) or not (0.0) per vehicle. The phases
    :func:`attitude_reference`, the law, :func:`attitude_output`.
    """
    nb = r.shape[0]
    attitude_reference(c, r, rd, filt_x, filt_v, out)
    rows = out[0 : 15 * nb].reshape((5, nb, 3))
    g = c[_GA_GAINS:_MIX_M]
    ga_gains = (g[0], g[1], g[2], g[3], g[4], g[5], g[6], g[7], g[8], g[9], g[10], g[11], g[12], g[13], g[14], g[15], g[16], g[17])
    af, inertia = c[_AF:_INERTIA], c[_INERTIA:_GA_GAINS]
    tau, surface = attitude_law(int(c[_CODE]), c[_DT], eta, w, rows[0], rows[1], rows[2], af, inertia, k1, k2, integral, noise, frozen, ga_gains)
    return attitude_output(c, tau, surface, thrust, frozen, mix_eff, mix_pinv, out)


#: the modules whose kernels are compiled into these: an edit in one recompiles them
cache_depends_on((attitude_law, attitude_reference, attitude_output, attitude_tick), (baselines, command_filter, ga_stsmc, mixer, registry))
